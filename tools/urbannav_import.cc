#include "tools/urbannav_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/ephemeris/ephemeris_store.h"
#include "core/imu/imu_csv.h"
#include "core/rinex/rinex_nav.h"
#include "core/rinex/rinex_obs.h"
#include "core/staged_output.h"
#include "core/urbannav/urbannav_calib.h"
#include "core/version.h"
#include "estimator/spp/spp_processor.h"
#include "tools/urbannav_bag.h"

namespace canyon::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

json Pose(const urbannav::SensorPose& p) {
  json r = json::array();
  for (int i = 0; i < 3; ++i) r.push_back({p.R_sensor_to_body(i, 0), p.R_sensor_to_body(i, 1),
                                           p.R_sensor_to_body(i, 2)});
  return {{"p_in_body_m", Vec(p.p_sensor_in_body_m)}, {"R_to_body", r}};
}

// The UrbanNav Hong Kong extrinsics (extrinsic.yaml of every HK sequence).
urbannav::Extrinsics DefaultExtrinsics() {
  urbannav::Extrinsics e;
  e.lidar.p_sensor_in_body_m = {0.0, 0.0, 0.28};
  e.antenna.p_sensor_in_body_m = {0.0, 0.86, -0.31};
  e.span.p_sensor_in_body_m = {0.0, 0.0, 0.14};
  return e;
}

Result<NavData> ReadNavs(const std::vector<std::string>& files, std::vector<std::string>* warn) {
  NavData all;
  for (size_t i = 0; i < files.size(); ++i) {
    Result<NavData> nav = ReadRinexNav(files[i]);
    if (!nav) return nav.error();
    if (!nav->warnings.empty()) {
      warn->push_back(files[i] + ": " + std::to_string(nav->warnings.size()) +
                      " damaged records skipped (first: " + nav->warnings[0].ToString() + ")");
    }
    if (i == 0) all.header = nav->header;
    NavHeader& h = all.header;
    if (!h.gps_klobuchar.valid) h.gps_klobuchar = nav->header.gps_klobuchar;
    if (!h.bds_klobuchar.valid) h.bds_klobuchar = nav->header.bds_klobuchar;
    if (!h.has_galileo_nequick && nav->header.has_galileo_nequick) {
      h.galileo_nequick = nav->header.galileo_nequick;
      h.has_galileo_nequick = true;
    }
    h.leap_seconds = std::max(h.leap_seconds, nav->header.leap_seconds);
    all.kepler.insert(all.kepler.end(), nav->kepler.begin(), nav->kepler.end());
    all.glonass.insert(all.glonass.end(), nav->glonass.begin(), nav->glonass.end());
  }
  all.header.version = 3.04;
  all.header.program = "canyon urbannav";
  all.header.comments.push_back("merged by canyon urbannav from " + std::to_string(files.size()) +
                                " file(s)");
  return all;
}

double MedianInterval(const ObsData& obs) {
  std::vector<double> d;
  for (size_t i = 1; i < obs.epochs.size(); ++i) d.push_back(obs.epochs[i].time - obs.epochs[i - 1].time);
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

// Where the local ENU frame sits: the first ground-truth point, else the first SPP fix of the
// rover, else its header position.
Result<LocalFrame> ChooseOrigin(const GroundTruth* gt, const ObsData& rover, const NavData& nav) {
  if (gt != nullptr && !gt->samples.empty()) return LocalFrame::FromEcef(gt->samples[0].p_span_ecef_m);
  EphemerisStore eph(nav);
  SppOptions opt;
  opt.smoothing = SppSmoothing::kNone;
  SppProcessor spp(eph, opt);
  for (size_t i = 0; i < rover.epochs.size() && i < 120; ++i) {
    const SppEpochResult r = spp.Process(rover.epochs[i]);
    if (r.valid) return LocalFrame::FromEcef(r.pos_ecef_m);
  }
  if (rover.header.approx_position_ecef_m.norm() > 6e6) {
    return LocalFrame::FromEcef(rover.header.approx_position_ecef_m);
  }
  return Failure("cannot place the local frame: no ground truth, no SPP fix in the first 120 "
                 "rover epochs and no APPROX POSITION in the rover header");
}

}  // namespace

Result<std::vector<double>> ParseNumberList(const std::string& text, size_t n,
                                            const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x)) {
      return BadInput(what + ": '" + item + "' is not a number");
    }
    v.push_back(x);
  }
  if (v.size() != n) {
    return BadInput(what + " needs " + std::to_string(n) + " comma-separated numbers, got " +
                    std::to_string(v.size()));
  }
  return v;
}

bool UrbanNavImportOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (rover_obs.empty()) return fail("--rover is required");
  if (navs.empty()) return fail("at least one --nav file is required");
  if (out_dir.empty()) return fail("-o DATASET is required");
  if (base_pos_ecef_m && base_obs.empty()) return fail("--base-pos without --base");
  if (base_pos_ecef_m && (base_pos_ecef_m->norm() < 6.0e6 || base_pos_ecef_m->norm() > 7.0e6)) {
    return fail("--base-pos is not near the earth's surface");
  }
  return true;
}

Result<UrbanNavImportSummary> ImportUrbanNav(const UrbanNavImportOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) return BadInput(why);
  for (const std::string& f : std::vector<std::string>{o.rover_obs, o.base_obs, o.bag, o.truth,
                                                       o.extrinsic, o.imu_param}) {
    if (!f.empty() && !fs::exists(f)) return NotFound("input file not found", f);
  }
  for (const std::string& f : o.navs) {
    if (!fs::exists(f)) return NotFound("navigation file not found", f);
  }
  UrbanNavImportSummary sum;
  Result<ObsData> rover = ReadRinexObs(o.rover_obs);
  if (!rover) return rover.error();
  if (rover->epochs.empty()) return BadInput("rover RINEX has no observation epochs", o.rover_obs);
  if (!rover->warnings.empty()) {
    sum.warnings.push_back(o.rover_obs + ": " + std::to_string(rover->warnings.size()) +
                           " damaged lines skipped (first: " + rover->warnings[0].ToString() + ")");
  }
  std::optional<ObsData> base;
  std::optional<Eigen::Vector3d> base_pos = o.base_pos_ecef_m;
  if (!o.base_obs.empty()) {
    Result<ObsData> b = ReadRinexObs(o.base_obs);
    if (!b) return b.error();
    base = std::move(b).value();
    if (!base_pos) {
      if (base->header.approx_position_ecef_m.norm() < 6e6) {
        return BadInput("base file has no APPROX POSITION XYZ: give --base-pos X,Y,Z", o.base_obs);
      }
      base_pos = base->header.approx_position_ecef_m;
    }
    base->header.approx_position_ecef_m = *base_pos;
  }
  Result<NavData> nav = ReadNavs(o.navs, &sum.warnings);
  if (!nav) return nav.error();
  urbannav::Extrinsics ext = DefaultExtrinsics();
  if (!o.extrinsic.empty()) {
    Result<urbannav::Extrinsics> e = urbannav::ReadExtrinsics(o.extrinsic);
    if (!e) return e.error();
    ext = *e;
  }
  std::optional<urbannav::ImuNoise> imu_noise;
  if (!o.imu_param.empty()) {
    Result<urbannav::ImuNoise> n = urbannav::ReadImuNoise(o.imu_param);
    if (!n) return n.error();
    imu_noise = *n;
  }
  GroundTruthOptions gopt;
  gopt.p_span_in_body_m = ext.span.p_sensor_in_body_m;
  gopt.p_ant_in_body_m = ext.antenna.p_sensor_in_body_m;
  gopt.tum_anchor = o.tum_anchor;
  std::optional<GroundTruth> gt;
  if (!o.truth.empty()) {
    Result<GroundTruth> g = LoadGroundTruth(o.truth, gopt);
    if (!g) return g.error();
    gt = std::move(g).value();
  }
  Result<LocalFrame> frame = ChooseOrigin(gt ? &*gt : nullptr, *rover, *nav);
  if (!frame) return frame.error();

  const GpsTime t0 = rover->epochs.front().time, t1 = rover->epochs.back().time;
  std::vector<TruthRecord> truth;
  if (gt) {
    std::vector<GpsTime> epochs;
    for (const ObsEpoch& e : rover->epochs) epochs.push_back(e.time);
    truth = TruthAtEpochs(*gt, epochs, *frame, gopt);
    if (truth.empty()) {
      return BadInput("ground truth (" + gt->samples.front().time.ToString() + " .. " +
                          gt->samples.back().time.ToString() +
                          " GPST) does not overlap the rover RINEX (" + t0.ToString() + " .. " +
                          t1.ToString() + ")",
                      o.truth);
    }
    sum.truth_samples = static_cast<int>(gt->samples.size());
    sum.truth_rows = static_cast<int>(truth.size());
  }

  Result<StagedOutput> out = StagedOutput::Begin(o.out_dir);
  if (!out) return out.error();
  std::optional<BagImportResult> bag;
  if (!o.bag.empty()) {
    BagImportOptions bo;
    bo.bag = o.bag;
    bo.imu_topic = o.imu_topic;
    bo.lidar_topic = o.lidar_topic;
    bo.lidar_model = o.lidar_model;
    bo.rinex_begin = t0;
    bo.rinex_end = t1;
    Result<BagImportResult> b = ImportBag(bo, &*out);
    if (!b) return b.error();
    bag = std::move(b).value();
    sum.warnings.insert(sum.warnings.end(), bag->warnings.begin(), bag->warnings.end());
    sum.imu_samples = static_cast<int>(bag->imu.size());
    sum.lidar_sweeps = bag->lidar_sweeps;
  }

  // Gaps in the rover RINEX (the F9P file's 120 s blackout): recorded, never filled.
  const double interval = MedianInterval(*rover);
  json gaps = json::array();
  for (size_t i = 1; i < rover->epochs.size(); ++i) {
    const double d = rover->epochs[i].time - rover->epochs[i - 1].time;
    if (interval > 0 && d > 3.0 * interval + 1e-3) {
      gaps.push_back({{"from", rover->epochs[i - 1].time.ToString()},
                      {"to", rover->epochs[i].time.ToString()}, {"duration_s", d}});
    }
  }
  sum.gnss_gaps = static_cast<int>(gaps.size());
  sum.rover_epochs = static_cast<int>(rover->epochs.size());
  sum.base_epochs = base ? static_cast<int>(base->epochs.size()) : 0;
  sum.nav_records = static_cast<int>(nav->kepler.size() + nav->glonass.size());

  for (Status s : {WriteRinexObs304(*rover, out->Path("gnss/rover.obs").string()),
                   WriteRinexNav304(*nav, out->Path("gnss/nav.rnx").string())}) {
    if (!s) return s.error();
  }
  if (base) {
    if (Status s = WriteRinexObs304(*base, out->Path("gnss/base.obs").string()); !s) return s.error();
  }
  if (!truth.empty()) {
    if (Status s = WriteTrajectoryCsv(out->Path("truth/trajectory.csv").string(), truth); !s) {
      return s.error();
    }
  }
  const bool has_imu = bag && !bag->imu.empty();
  if (has_imu) {
    if (Status s = imu::WriteImuCsv(out->Path("imu.csv").string(), bag->imu); !s) return s.error();
  }

  json j;
  j["software"] = {{"name", "canyon"}, {"version", kVersion}};
  j["scene"] = {{"name", "urbannav"}, {"path", o.rover_obs}};
  j["source"] = {{"kind", "real"}, {"rover", o.rover_obs}, {"base", o.base_obs}, {"nav", o.navs},
                 {"bag", o.bag}, {"truth", o.truth}, {"extrinsic", o.extrinsic}};
  const Geodetic org = frame->origin();
  j["origin"] = {{"lat_deg", org.lat_rad * kRadToDeg}, {"lon_deg", org.lon_rad * kRadToDeg},
                 {"h_m", org.h_m}};
  j["start"] = {{"week", t0.week()}, {"tow_s", t0.tow_s()}};
  j["duration_s"] = t1 - t0;
  j["base"] = {{"enabled", base.has_value()}, {"rate_hz", 0.0}};
  if (base) {
    j["base"]["position_ecef_m"] = Vec(*base_pos);
    const double bi = MedianInterval(*base);
    j["base"]["rate_hz"] = bi > 0 ? 1.0 / bi : 0.0;
  }
  j["frames"] = {{"body", "IMU frame: x right, y forward, z up (UrbanNav)"},
                 {"enu_origin", gt ? "first ground-truth point (SPAN)" : "first SPP fix"}};
  json signals = json::object();
  for (const auto& [sys, codes] : rover->header.obs_types) signals[std::string(1, sys)] = codes;
  j["gnss"] = {{"rate_hz", interval > 0 ? 1.0 / interval : 0.0}, {"signals", signals},
               {"lever_arm_body_m", Vec(ext.antenna.p_sensor_in_body_m)},
               {"ephemeris", "broadcast"}, {"epochs", sum.rover_epochs}, {"gaps", gaps}};
  j["imu"] = {{"enabled", has_imu}, {"model", "urbannav_mti10"},
              {"rate_hz", has_imu ? bag->imu_rate_hz : 0.0}, {"topic", o.imu_topic}};
  if (imu_noise) {
    j["imu"]["noise"] = {{"gyr_n", imu_noise->gyr_n}, {"gyr_w", imu_noise->gyr_w},
                         {"acc_n", imu_noise->acc_n}, {"acc_w", imu_noise->acc_w}};
  }
  const bool has_lidar = bag && bag->lidar_sweeps > 0;
  j["lidar"] = {{"enabled", has_lidar}, {"model", o.lidar_model}, {"topic", o.lidar_topic},
                {"sweeps", sum.lidar_sweeps}, {"rate_hz", has_lidar ? bag->lidar_rate_hz : 0.0},
                {"p_lidar_in_body_m", Vec(ext.lidar.p_sensor_in_body_m)},
                {"has_ring", has_lidar && bag->lidar_has_ring},
                {"has_time", has_lidar && bag->lidar_has_time}};
  j["extrinsics"] = {{"lidar", Pose(ext.lidar)}, {"antenna", Pose(ext.antenna)},
                     {"span", Pose(ext.span)}};
  j["truth"] = {{"enabled", !truth.empty()}};
  if (gt) {
    j["truth"]["format"] = gt->format;
    j["truth"]["attitude"] = gt->attitude_source;
    j["truth"]["samples"] = sum.truth_samples;
    j["truth"]["rows"] = sum.truth_rows;
    j["truth"]["span"] = {gt->samples.front().time.ToString(), gt->samples.back().time.ToString()};
    j["truth"]["reference"] = "SPAN point moved to the body origin and antenna (docs/urbannav.md)";
  }
  j["files"] = {{"rover_obs", "gnss/rover.obs"}, {"nav", "gnss/nav.rnx"}};
  if (base) j["files"]["base_obs"] = "gnss/base.obs";
  if (!truth.empty()) j["files"]["trajectory"] = "truth/trajectory.csv";
  if (has_imu) j["files"]["imu"] = "imu.csv";
  if (has_lidar) j["files"]["lidar"] = "lidar/";
  if (Status s = WriteFileAtomic(out->Path("meta.json"), j.dump(2) + "\n"); !s) return s.error();
  if (Status s = out->Commit(); !s) return s.error();
  return sum;
}

}  // namespace canyon::cli
