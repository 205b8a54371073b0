#include "estimator/rtk/satellite_rows.h"
#include "estimator/tdla/tdla_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/evaluation/satellites_csv.h"
#include "core/imu/gravity.h"
#include "core/imu/imu_csv.h"
#include "core/lidar/sweep_file.h"
#include "core/rinex/rinex_nav.h"
#include "core/rinex/rinex_obs.h"
#include "core/solution/pos_file.h"
#include "core/staged_output.h"
#include "core/trajectory.h"
#include "estimator/lidar/scan_cloud.h"
#include "estimator/lio/lio_dataset.h"
#include "estimator/lio/lio_estimator.h"

namespace canyon::tdla {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool CarriesObservations(const ObsEpoch& e) { return e.flag == 0 || e.flag == 1 || e.flag == 6; }

// Each rover epoch with the latest base epoch at or before it (5 ms tolerance, max age 30 s).
std::vector<GnssEpochInput> PairEpochs(const ObsData& rover, const ObsData& base) {
  std::vector<const ObsEpoch*> b;
  for (const ObsEpoch& e : base.epochs) {
    if (CarriesObservations(e)) b.push_back(&e);
  }
  std::vector<GnssEpochInput> out;
  size_t j = 0;
  for (const ObsEpoch& r : rover.epochs) {
    if (!CarriesObservations(r)) continue;
    while (j + 1 < b.size() && b[j + 1]->time - r.time <= 0.005) ++j;
    GnssEpochInput in;
    in.rover = &r;
    if (j < b.size()) {
      const double age = r.time - b[j]->time;
      if (age >= -0.005 && age <= 30.0) in.base = b[j];
    }
    out.push_back(in);
  }
  return out;
}

}  // namespace

bool ApplyTdlaMethod(const std::string& method, TdlaWindowOptions* o) {
  if (method == "3dla") {
    o->nlos_exclusion = false;
    o->lidar_slip_detection = true;
  } else if (method == "3dla-ne") {
    o->nlos_exclusion = true;
    o->lidar_slip_detection = true;
  } else if (method == "3dla-cl") {
    // The full method without the LiDAR/IMU-aided slip checks (the triple difference and the
    // link gate): the LLI only.
    o->nlos_exclusion = true;
    o->lidar_slip_detection = false;
  } else {
    return false;
  }
  return true;
}

Result<TdlaRunSummary> RunTdlaOnDataset(const TdlaRunRequest& in) {
  TdlaRunSummary summary;
  const auto t_begin = Clock::now();
  const fs::path d(in.dataset);
  if (in.dataset.empty() || !fs::is_directory(d)) return NotFound("dataset folder not found", in.dataset);
  TdlaWindowOptions wopt = in.window;
  if (!ApplyTdlaMethod(in.method, &wopt)) return BadInput("unknown 3DLA method '" + in.method + "'");
  wopt.graph.max_free_nodes = wopt.graph_window_nodes;
  std::string why;
  if (!wopt.IsValid(&why)) return BadInput("3dla options: " + why);
  auto meta = lio::ReadLioDatasetMeta(d);
  if (!meta.ok()) return meta.error();
  lio::LioOptions lopt;
  lopt.window_keyframes = in.lio_window;
  lopt.map_keyframes = in.lio_map_keyframes;
  lopt.lidar_loss = in.lidar_loss;
  lopt.features.max_patch_half_window = in.ground_patch_window;
  lopt.extrinsic = meta->Extrinsic();
  for (const std::string& w : meta->FallbackWarnings()) summary.warnings.push_back(w);
  const int64_t time_offset_ns = meta->LidarTimeOffsetNs();
  lopt.earth_rotation = meta->earth_rotation;
  if (!lopt.IsValid(&why)) return BadInput("lio options: " + why);

  // Inputs.
  auto t0 = Clock::now();
  auto imu = imu::ReadImuCsv((d / "imu.csv").string());
  if (!imu.ok()) return imu.error();
  if (imu->size() < 2) return BadInput("imu.csv has fewer than 2 samples", (d / "imu.csv").string());
  const std::string rover_path = in.rover.empty() ? (d / "gnss" / "rover.obs").string() : in.rover;
  const std::string base_path = in.base.empty() ? (d / "gnss" / "base.obs").string() : in.base;
  std::vector<std::string> navs = in.navs;
  if (navs.empty()) navs.push_back((d / "gnss" / "nav.rnx").string());
  Result<ObsData> rover = ReadRinexObs(rover_path);
  if (!rover) return rover.error();
  Result<ObsData> base = ReadRinexObs(base_path);
  if (!base) return base.error();
  EphemerisStore eph;
  for (const std::string& f : navs) {
    Result<NavData> nav = ReadRinexNav(f);
    if (!nav) return nav.error();
    eph.Add(*nav);
  }
  Eigen::Vector3d p_base = base->header.approx_position_ecef_m;
  if (in.base_pos) p_base = *in.base_pos;
  else if (meta->base_ecef_m) p_base = *meta->base_ecef_m;
  if (!p_base.allFinite() || p_base.norm() < 6.0e6 || p_base.norm() > 7.0e6) {
    return BadInput("no usable base position; give --base-pos=X,Y,Z");
  }
  const double read_s = Since(t0);

  auto init_r = lio::InitialState(d, in.init_pose, imu->front().time, nullptr);
  if (!init_r.ok()) return init_r.error();
  const lio::KeyframeState init = *init_r;
  const LocalFrame frame(meta->origin);
  std::vector<std::pair<GpsTime, Eigen::Vector3d>> gyro;
  gyro.reserve(imu->size());
  for (const auto& s : *imu) gyro.emplace_back(s.time, s.w_body_radps);
  TdlaWindow window(wopt, frame, meta->lever_arm_m, meta->Extrinsic(), PairEpochs(*rover, *base),
                    &eph, rover->header, base->header, p_base, std::move(gyro));
  const Eigen::Vector3d g = imu::GravityInEnu(frame, init.p_enu_m());
  lio::LioEstimator est(lopt, std::move(*imu), g, imu::EarthRateInEnu(frame));
  est.SetExtension(&window);
  est.Initialize(init);

  const auto files = lio::SweepFiles(d / "lidar");
  if (files.empty()) return NotFound("no LiDAR sweeps", (d / "lidar").string());
  int unreadable = 0;
  double read_sweeps_s = 0.0;
  std::vector<TdlaFrameOutput> outs;
  const auto t_est = Clock::now();
  int64_t first_ns = 0;
  for (const fs::path& f : files) {
    t0 = Clock::now();
    auto sweep = lidar::ReadSweepFile(f);
    read_sweeps_s += Since(t0);
    if (!sweep.ok()) {
      summary.warnings.push_back("skipping sweep: " + sweep.error().ToString());
      ++unreadable;
      continue;
    }
    if (first_ns == 0) first_ns = sweep->start_gpst_ns;
    if (in.max_duration_s > 0 && (sweep->start_gpst_ns - first_ns) * 1e-9 > in.max_duration_s) break;
    lidar::ScanCloud cloud = lidar::FromSweep(*sweep);
    cloud.start_gpst_ns -= time_offset_ns;  // LiDAR clock -> GPST
    (void)est.ProcessSweep(std::move(cloud));
    for (TdlaFrameOutput& o : window.TakeOutputs()) outs.push_back(std::move(o));
  }
  const double estimate_s = Since(t_est);
  // Epochs before the first LiDAR frame are reported when the second frame starts.
  std::stable_sort(outs.begin(), outs.end(),
                   [](const TdlaFrameOutput& a, const TdlaFrameOutput& b) { return a.time < b.time; });
  const lio::LioStats& ls = est.stats();
  const TdlaStats& ts = window.stats();

  // Outputs.
  t0 = Clock::now();
  std::vector<PosRecord> pos;
  std::string sats = SatellitesCsvHeader() + "\n";
  std::string epochs =
      "week,tow,quality,num_sats,num_ambiguities,ratio,adop_cycles,adop_no_vs_cycles,num_nlos,"
      "slips,td_slips,keyframe\n";
  char buf[256];
  for (const TdlaFrameOutput& o : outs) {
    PosRecord p;
    p.time = o.time;
    p.pos_ecef_m = frame.EnuToEcef(o.p_antenna_enu_m);
    p.quality = static_cast<int>(o.quality);
    p.num_sats = o.num_sats;
    p.ratio = std::min(o.ratio, 999.9);
    if (o.quality == RtkQuality::kFix) ++summary.fixed;
    else if (o.quality == RtkQuality::kFloat) ++summary.float_;
    else ++summary.no_gnss;
    pos.push_back(p);
    for (const RtkSatRecord& r : o.sats) {
      sats += FormatSatelliteRow(ToSatelliteRow(o.time, r)) + "\n";
    }
    std::snprintf(buf, sizeof(buf), "%d,%.3f,%d,%d,%d,%.3f,%.5f,%.5f,%d,%d,%d,%d\n", o.time.week(),
                  o.time.tow_s(), static_cast<int>(o.quality), o.num_sats, o.num_ambiguities,
                  std::min(o.ratio, 999.9), o.adop_cycles, o.adop_no_vs_cycles, o.num_nlos,
                  o.num_slips, o.num_td_slips, o.keyframe ? 1 : 0);
    epochs += buf;
  }
  PosHeaderInfo info;
  info.program = "canyon estimate -m " + in.method;
  info.input_files = {rover_path, base_path, (d / "imu.csv").string(), (d / "lidar").string()};
  info.pos_mode = "3DLA GNSS-RTK (" + in.method + ")";
  Result<StagedOutput> out = StagedOutput::Begin(in.out);
  if (!out) return out.error();
  const double duration_s = outs.empty() ? 0.0 : outs.back().time - outs.front().time + 0.1;
  nlohmann::json j;
  j["dataset"] = in.dataset;
  j["method"] = in.method;
  j["options"] = {{"nlos_exclusion", wopt.nlos_exclusion},
                  {"nlos_map", wopt.corrected_map ? "corrected" : "drifted"},
                  {"pcm_window_keyframes", wopt.nlos.window_keyframes},
                  {"lidar_slip_detection", wopt.lidar_slip_detection},
                  {"triple_difference", wopt.triple_difference},
                  {"vs_weight", wopt.vs.vs_weight},
                  {"doppler_to_code_ratio", wopt.weights.doppler_to_code_ratio},
                  {"code_to_phase_ratio", wopt.weights.code_to_phase_ratio},
                  {"ambiguity_to_phase_ratio", wopt.weights.ambiguity_to_phase_ratio},
                  {"map_offset", !wopt.map_offset ? "off" : wopt.map_offset_drift_rate ? "drift" : "on"},
                  {"drift_rate_frame", wopt.drift_rate_vehicle_frame ? "vehicle" : "enu"},
                  {"nlos_cn0_margin_db", wopt.nlos.cn0_margin_db},
                  {"nlos_cn0_only_margin_db", wopt.nlos.cn0_only_margin_db},
                  {"nlos_flag_hold_s", wopt.nlos.flag_hold_s},
                  {"link_jump_gate_m", wopt.link_jump_gate_m},
                  {"link_jump_gate_mps", wopt.link_jump_gate_mps},
                  {"link_jump_suspends", wopt.link_jump_suspends},
                  {"td_threshold_cycles", wopt.slips.threshold_cycles},
                  {"code_deweight_margin_db", wopt.nlos.code_deweight_margin_db},
                  {"hold_sigma_cycles", wopt.hold_sigma_cycles},
                  {"offset_rw_horizontal_m_per_sqrt_m", wopt.map_offset_rw_m_per_sqrt_m},
                  {"offset_rw_up_m_per_sqrt_m", wopt.map_offset_drift_rate ? wopt.drift_rw_up_m_per_sqrt_m
                                                                          : wopt.map_offset_rw_m_per_sqrt_m},
                  {"min_epoch_code_pairs", wopt.min_epoch_code_pairs},
                  {"hold_min_pairs", wopt.hold_min_pairs},
                  {"vs_per_frame", wopt.vs.points_per_keyframe},
                  {"vs_map", VsMapName(wopt.vs.map)},
                  {"vs_map_keyframes", wopt.vs.fixed_map_keyframes},
                  {"lio_window_keyframes", lopt.window_keyframes},
                  {"lio_map_keyframes", lopt.map_keyframes},
                  {"lidar_loss", lio::RobustLossName(lopt.lidar_loss)},
                  {"ground_patch_window", lopt.features.max_patch_half_window},
                  {"code_loss", lio::RobustLossName(wopt.code_loss)},
                  {"elevation_mask_deg", wopt.elevation_mask_deg},
                  {"ratio_threshold", wopt.ratio_threshold},
                  {"min_fix_ambiguities", wopt.min_fix_ambiguities},
                  {"partial_fix", wopt.partial_fix},
                  {"max_code_residual_sigma", wopt.max_code_residual_sigma},
                  {"cold_fix_confirm_epochs", wopt.cold_fix_confirm_epochs},
                  {"cold_fix_max_adop_cycles", wopt.cold_fix_max_adop_cycles},
                  {"cold_fix_min_ambiguities", wopt.cold_fix_min_ambiguities},
                  {"cold_fix_recent_s", wopt.cold_fix_recent_s}};
  j["frames"] = outs.size();
  j["keyframes"] = ls.keyframes;
  j["fixed"] = summary.fixed;
  j["float"] = summary.float_;
  j["no_gnss_frames"] = summary.no_gnss;
  j["gnss"] = {{"epochs", ts.epochs}, {"attached", ts.epochs_attached},
               {"without_base", ts.epochs_without_base}, {"fewer_than_4_sats", ts.epochs_few_sats},
               {"fix_attempts", ts.fix_attempts}, {"fixes", ts.fixes},
               {"fixes_rejected_by_residual", ts.fixes_rejected},
               {"nlos_excluded", ts.nlos_excluded}, {"td_slips", ts.td_slips},
               {"lli_slips", ts.lli_slips}, {"code_gated", ts.code_gated},
               {"phase_outliers", ts.phase_outliers},
               {"code_outliers", ts.code_outliers}, {"code_reanchors", ts.code_reanchors},
               {"link_jumps", ts.link_jumps},
               {"vs_candidates", ts.vs_candidates}, {"vs_factors", ts.vs_factors},
               {"cold_fixes_waiting", ts.cold_fixes_waiting},
               {"partial_fixes", ts.partial_fixes},
               {"held_fixes", ts.held_fixes}, {"held_only_epochs", ts.held_only_epochs},
               {"codes_deweighted", ts.codes_deweighted},
               {"master_changes_bridged", ts.master_changes},
               {"graph_optimisations", ts.graph_optimisations}};
  j["warnings"] = {{"unreadable_sweeps", unreadable}, {"empty_sweeps", ls.skipped_empty_sweeps},
                   {"nan_points_dropped", ls.nan_points_dropped},
                   {"backwards_sweeps", ls.skipped_backwards_sweeps},
                   {"sweeps_without_imu", ls.skipped_sweeps_without_imu},
                   {"imu_gaps", ls.imu_gaps}, {"imu_only_frames", ls.imu_only_frames}};
  const double write_s = Since(t0);
  j["timings_s"] = {{"read_gnss_imu", read_s}, {"read_sweeps", read_sweeps_s},
                    {"deskew", ls.deskew_s}, {"features", ls.features_s},
                    {"correspondences", ls.correspondences_s},
                    {"optimisation", ls.optimisation_s}, {"marginalisation", ls.marginalisation_s},
                    {"lio_map", ls.map_s}, {"gnss_preprocessing", ts.gnss_prep_s},
                    {"nlos_map", ts.nlos_s}, {"virtual_satellites", ts.vs_s},
                    {"ambiguity_resolution", ts.ambiguity_s}, {"pose_graph", ts.pose_graph_s},
                    {"estimate_total", estimate_s}, {"write", write_s}, {"total", Since(t_begin)}};
  j["data_duration_s"] = duration_s;
  j["realtime_factor"] = estimate_s > 0 ? duration_s / estimate_s : 0.0;
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"solution.pos", FormatPosFile(info, pos)},
                                   {"satellites.csv", sats},
                                   {"tdla_epochs.csv", epochs},
                                   {"run.json", j.dump(2) + "\n"}}) {
    Status w = WriteFileAtomic(out->Path(name), text);
    if (!w) return w.error();
  }
  Status c = out->Commit();
  if (!c) return c.error();
  summary.frames = static_cast<int>(outs.size());
  summary.estimate_s = estimate_s;
  summary.realtime_factor = estimate_s > 0 ? duration_s / estimate_s : 0.0;
  if (outs.empty()) return Failure("no sweep could be processed");
  return summary;
}

}  // namespace canyon::tdla
