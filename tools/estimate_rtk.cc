#include "tools/estimate_rtk.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/ephemeris/ephemeris_store.h"
#include "core/evaluation/satellites_csv.h"
#include "core/rinex/rinex_nav.h"
#include "core/rinex/rinex_obs.h"
#include "core/solution/pos_file.h"
#include "core/staged_output.h"
#include "estimator/rtk/satellite_rows.h"
#include "estimator/rtk/rtk_run.h"
#include "tools/command_registry.h"
#include "tools/progress_bar.h"

namespace canyon::cli {
namespace {

namespace fs = std::filesystem;

// Base position from DATASET/meta.json: base.position_ecef_m, base_position_ecef_m or
// base_ecef_m, as [x, y, z] (m).
Result<std::optional<Eigen::Vector3d>> BaseFromMeta(const std::string& dataset) {
  const fs::path meta = fs::path(dataset) / "meta.json";
  if (dataset.empty() || !fs::exists(meta)) return std::optional<Eigen::Vector3d>{};
  std::ifstream in(meta);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return BadInput("not valid JSON", meta.string());
  const nlohmann::json* v = nullptr;
  if (j.contains("base") && j["base"].is_object() && j["base"].contains("position_ecef_m")) {
    v = &j["base"]["position_ecef_m"];
  } else if (j.contains("base_position_ecef_m")) {
    v = &j["base_position_ecef_m"];
  } else if (j.contains("base_ecef_m")) {
    v = &j["base_ecef_m"];
  }
  if (v == nullptr) return std::optional<Eigen::Vector3d>{};
  if (!v->is_array() || v->size() != 3 || !(*v)[0].is_number() || !(*v)[1].is_number() ||
      !(*v)[2].is_number()) {
    return BadInput("base position must be [x, y, z] in metres", meta.string(), 0,
                    "base.position_ecef_m");
  }
  return std::optional<Eigen::Vector3d>(
      Eigen::Vector3d((*v)[0].get<double>(), (*v)[1].get<double>(), (*v)[2].get<double>()));
}

PosRecord ToPos(const RtkEpochSolution& s) {
  PosRecord p;
  p.time = s.time;
  p.pos_ecef_m = s.p_ecef_m;
  p.quality = static_cast<int>(s.quality);
  p.num_sats = s.num_sats;
  const Eigen::Matrix3d& c = s.cov_ecef_m2;
  p.sd_m = {std::sqrt(std::max(0.0, c(0, 0))), std::sqrt(std::max(0.0, c(1, 1))),
            std::sqrt(std::max(0.0, c(2, 2))), SignedSqrt(c(0, 1)), SignedSqrt(c(1, 2)),
            SignedSqrt(c(2, 0))};
  p.age_s = s.age_s;
  p.ratio = std::min(s.ratio, 999.9);
  return p;
}

std::string SatellitesCsv(const RtkRunResult& run) {
  std::string s = SatellitesCsvHeader() + "\n";
  for (const RtkEpochSolution& e : run.epochs) {
    for (const RtkSatRecord& r : e.sats) {
      s += FormatSatelliteRow(ToSatelliteRow(e.time, r)) + "\n";
    }
  }
  return s;
}

std::string EpochsCsv(const RtkRunResult& run) {
  std::string s = "week,tow,quality,num_sats,ratio,adop_cycles,success_rate_bootstrap,"
                  "num_fixed_ambiguities,slips,age_s,receiver_clock_s,code_excluded\n";
  char buf[256];
  for (const RtkEpochSolution& e : run.epochs) {
    std::snprintf(buf, sizeof(buf), "%d,%.3f,%d,%d,%.3f,%.5f,%.6f,%d,%d,%.3f,%.9f,%d\n",
                  e.time.week(), e.time.tow_s(), static_cast<int>(e.quality), e.num_sats,
                  std::min(e.ratio, 999.9), e.adop_cycles, e.success_rate_bootstrap,
                  e.num_fixed_ambiguities, e.slips, e.age_s, e.receiver_clock_s, e.code_excluded);
    s += buf;
  }
  return s;
}

nlohmann::json OptionsJson(const RtkOptions& o) {
  return {{"num_frequencies", o.num_frequencies},
          {"systems", {{"gps", o.use_gps}, {"glonass", o.use_glonass}, {"galileo", o.use_galileo},
                       {"beidou", o.use_beidou}, {"qzss", o.use_qzss}}},
          {"elevation_mask_deg", o.elevation_mask_deg},
          {"dynamics", o.dynamics},
          {"ar_mode", o.ar_mode == ArMode::kFixAndHold ? "fix-and-hold"
                      : o.ar_mode == ArMode::kContinuous ? "continuous"
                      : o.ar_mode == ArMode::kInstantaneous ? "instantaneous" : "off"},
          {"ratio_threshold", o.ratio_threshold},
          {"min_lock_count", o.min_lock_count},
          {"min_fix_to_hold", o.min_fix_to_hold},
          {"max_outage_epochs", o.max_outage_epochs},
          {"glonass_ar", o.glonass_ar},
          {"beidou_ar", o.beidou_ar},
          {"slip_threshold_m", o.slip_threshold_m},
          {"doppler_slip_threshold_cycles", o.doppler_slip_threshold_cycles},
          {"max_innovation_m", o.max_innovation_m},
          {"max_age_s", o.max_age_s},
          {"phase_sigma_a_m", o.weights.phase_a_m},
          {"phase_sigma_b_m", o.weights.phase_b_m},
          {"code_to_phase_ratio", {o.weights.code_to_phase_ratio[0], o.weights.code_to_phase_ratio[1]}},
          {"initial_ambiguity_sigma_cycles", o.initial_ambiguity_sigma_cycles},
          {"troposphere", "saastamoinen dry + niell hydrostatic (DD)"},
          {"ionosphere", "none (DD)"}};
}

}  // namespace

int RunRtkEstimate(const RtkEstimateInputs& in) {
  const auto t0 = std::chrono::steady_clock::now();
  if (in.base.empty()) return ReportError(BadInput("-m rtk needs --base B.obs (or DATASET/gnss/base.obs)"));
  RtkOptions opt;
  opt.elevation_mask_deg = in.elevation_mask_deg;
  std::string why;
  if (!opt.IsValid(&why)) return ReportError(BadInput("rtk options: " + why));

  Result<ObsData> rover = ReadRinexObs(in.rover);
  if (!rover) return ReportError(rover.error());
  for (const Error& w : rover->warnings) Warn(w.ToString());
  Result<ObsData> base = ReadRinexObs(in.base);
  if (!base) return ReportError(base.error());
  for (const Error& w : base->warnings) Warn(w.ToString());
  EphemerisStore eph;
  for (const std::string& f : in.navs) {
    Result<NavData> nav = ReadRinexNav(f);
    if (!nav) return ReportError(nav.error());
    for (const Error& w : nav->warnings) Warn(w.ToString());
    eph.Add(*nav);
  }
  // Base position: --base-pos, else meta.json, else the base header's APPROX POSITION XYZ.
  Eigen::Vector3d p_base = base->header.approx_position_ecef_m;
  std::string base_source = "base RINEX APPROX POSITION XYZ";
  auto meta = BaseFromMeta(in.dataset);
  if (!meta) return ReportError(meta.error());
  if (in.base_pos) {
    p_base = *in.base_pos;
    base_source = "--base-pos";
  } else if (*meta) {
    p_base = **meta;
    base_source = "meta.json";
  }
  if (p_base.norm() < 6.0e6 || p_base.norm() > 7.0e6) {
    return ReportError(BadInput("no usable base position (" + base_source +
                                " is not near the earth's surface); give --base-pos=X,Y,Z"));
  }
  const auto t1 = std::chrono::steady_clock::now();
  std::unique_ptr<ProgressBar> bar;  // created with the epoch count RunRtk reports
  Result<RtkRunResult> run = RunRtk(*rover, *base, eph, p_base, opt, [&bar](int done, int total) {
    if (!bar) bar = std::make_unique<ProgressBar>("estimate rtk", total, "epochs");
    bar->Update(done);
  });
  if (bar) bar->Finish();
  if (!run) return ReportError(run.error());
  const auto t2 = std::chrono::steady_clock::now();

  std::vector<PosRecord> pos;
  int fixed = 0;
  std::array<bool, kNumSystems> seen{};
  for (const RtkEpochSolution& e : run->epochs) {
    if (e.quality == RtkQuality::kNone) continue;
    pos.push_back(ToPos(e));
    fixed += e.quality == RtkQuality::kFix;
    for (const RtkSatRecord& r : e.sats) {
      if (r.used) seen[static_cast<int>(r.sat.system)] = true;
    }
  }
  PosHeaderInfo info;
  info.program = "canyon estimate -m rtk";
  info.input_files = {in.rover, in.base};
  for (const std::string& f : in.navs) info.input_files.push_back(f);
  info.pos_mode = "Kinematic";
  info.elevation_mask_deg = opt.elevation_mask_deg;
  info.navi_sys.clear();
  const char* names[kNumSystems] = {"GPS", "GLO", "GAL", "BDS", "QZS", "SBS", "IRN"};
  for (int k = 0; k < kNumSystems; ++k) {
    if (seen[k]) info.navi_sys += (info.navi_sys.empty() ? "" : " ") + std::string(names[k]);
  }
  char ref[128];
  std::snprintf(ref, sizeof(ref), "ref pos   : %.4f %.4f %.4f", p_base.x(), p_base.y(), p_base.z());
  info.extra = {"amb res   : Fix and Hold", "val thres : " + std::to_string(opt.ratio_threshold),
                ref};

  Result<StagedOutput> out = StagedOutput::Begin(in.out);
  if (!out) return ReportError(out.error());
  nlohmann::json j;
  j["dataset"] = in.dataset;
  j["rover"] = in.rover;
  j["base"] = in.base;
  j["nav"] = in.navs;
  j["method"] = "rtk";
  j["base_position_ecef_m"] = {p_base.x(), p_base.y(), p_base.z()};
  j["base_position_source"] = base_source;
  j["options"] = OptionsJson(opt);
  j["epochs"] = run->rover_epochs;
  j["paired_epochs"] = run->paired_epochs;
  j["solutions"] = pos.size();
  j["fixed"] = fixed;
  const auto t3 = std::chrono::steady_clock::now();
  j["timings_s"] = {{"read", std::chrono::duration<double>(t1 - t0).count()},
                    {"estimate", std::chrono::duration<double>(t2 - t1).count()},
                    {"write", std::chrono::duration<double>(t3 - t2).count()}};
  const std::pair<std::string, std::string> files[] = {
      {"solution.pos", FormatPosFile(info, pos)},
      {"satellites.csv", SatellitesCsv(*run)},
      {"rtk_epochs.csv", EpochsCsv(*run)},
      {"run.json", j.dump(2) + "\n"}};
  for (const auto& [name, text] : files) {
    Status w = WriteFileAtomic(out->Path(name), text);
    if (!w) return ReportError(w.error());
  }
  Status c = out->Commit();
  if (!c) return ReportError(c.error());
  std::cout << "canyon estimate -m rtk: " << pos.size() << " of " << run->rover_epochs
            << " epochs solved, " << fixed << " fixed -> "
            << (fs::path(in.out) / "solution.pos").string() << "\n";
  if (pos.empty()) return ReportError(Failure("no epoch could be solved"));
  return 0;
}

}  // namespace canyon::cli
