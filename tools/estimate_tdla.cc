#include "tools/estimate_tdla.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/evaluation/csv_table.h"
#include "core/geodesy.h"
#include "core/solution/pos_file.h"
#include "core/staged_output.h"
#include "estimator/lio/lio_dataset.h"
#include "estimator/tdla/pose_graph.h"
#include "estimator/tdla/tdla_run.h"
#include "tools/command_registry.h"
#include "tools/estimate_lio.h"
#include "tools/estimate_rtk.h"

namespace canyon::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Nodes optimised after each GNSS prior in -m lc (10 s of LIO frames at 10 Hz).
constexpr int kLcGraphWindow = 100;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct LioPose {
  GpsTime time;
  tdla::MapPose pose;
};

// OUT/lio/poses.csv of `-m lio`: week, tow, e, n, u, qw, qx, qy, qz (body, ENU).
Result<std::vector<LioPose>> ReadLioPoses(const fs::path& file) {
  auto t = CsvTable::Read(file);
  if (!t.ok()) return t.error();
  const char* names[] = {"week", "tow", "e", "n", "u", "qw", "qx", "qy", "qz"};
  int c[9];
  for (int i = 0; i < 9; ++i) {
    c[i] = t->Column(names[i]);
    if (c[i] < 0) return BadInput(std::string("missing column ") + names[i], file.string(), 1);
  }
  std::vector<LioPose> out;
  for (size_t r = 0; r < t->rows().size(); ++r) {
    double v[9];
    for (int i = 0; i < 9; ++i) {
      auto x = t->Number(r, c[i]);
      if (!x.ok()) return x.error();
      v[i] = *x;
    }
    LioPose p;
    p.time = GpsTime::FromWeekTow(static_cast<int>(v[0]), v[1]);
    p.pose.p_enu_m = {v[2], v[3], v[4]};
    p.pose.q_enu_body = Eigen::Quaterniond(v[5], v[6], v[7], v[8]).normalized();
    out.push_back(p);
  }
  return out;
}

Status CopyFile(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) return Failure("cannot copy " + from.string() + ": " + ec.message());
  return Status::Ok();
}

int RunLc(const TdlaEstimateInputs& in) {
  const auto t_begin = Clock::now();
  if (in.dataset.empty()) return ReportError(BadInput("-m lc needs a DATASET folder (LiDAR, IMU)"));
  auto meta = lio::ReadLioDatasetMeta(in.dataset);  // origin and gnss.lever_arm_body_m
  if (!meta.ok()) return ReportError(meta.error());
  const fs::path out_dir(in.out);

  auto t0 = Clock::now();
  if (int rc = RunRtkEstimate({in.dataset, in.rover, in.base, in.navs, in.base_pos,
                               (out_dir / "rtk").string(), in.elevation_mask_deg});
      rc != 0) {
    return rc;
  }
  const double rtk_s = Since(t0);
  t0 = Clock::now();
  if (int rc = RunLioEstimate({in.dataset, (out_dir / "lio").string(), in.init_pose,
                               in.lio_window, in.lio_max_duration_s, in.lidar_loss,
                               in.ground_patch_window, in.lio_map_keyframes});
      rc != 0) {
    return rc;
  }
  const double lio_s = Since(t0);

  t0 = Clock::now();
  auto rtk = ReadPosFile(out_dir / "rtk" / "solution.pos");
  if (!rtk.ok()) return ReportError(rtk.error());
  auto lio = ReadLioPoses(out_dir / "lio" / "poses.csv");
  if (!lio.ok()) return ReportError(lio.error());
  const LocalFrame frame(meta->origin);
  tdla::PoseGraphOptions pg;
  pg.max_free_nodes = kLcGraphWindow;
  std::string why;
  if (!pg.IsValid(&why)) return ReportError(BadInput("pose graph options: " + why));
  tdla::GlobalPoseGraph graph(pg, meta->lever_arm_m);

  std::vector<PosRecord> pos;
  int priors_fixed = 0, priors_float = 0, optimisations = 0;
  size_t j = 0;
  const std::vector<PosRecord>& rr = rtk->records;
  for (size_t i = 0; i < lio->size(); ++i) {
    const LioPose& f = (*lio)[i];
    graph.AddKeyframe(static_cast<int64_t>(i), f.pose);
    while (j < rr.size() && rr[j].time - f.time < -0.02) ++j;
    int quality = static_cast<int>(SolutionQuality::kSingle);
    if (j < rr.size() && std::abs(rr[j].time - f.time) <= 0.02 &&
        (rr[j].quality == 1 || rr[j].quality == 2)) {
      const Eigen::Vector3d p_enu = frame.EcefToEnu(rr[j].pos_ecef_m);
      Eigen::Vector3d sigma = Eigen::Vector3d::Constant(pg.fixed_sigma_m);
      if (rr[j].quality == 2) {
        // sdx, sdy, sdz of the ECEF covariance, rotated loosely to ENU by their norm.
        const double s = std::sqrt((rr[j].sd_m[0] * rr[j].sd_m[0] + rr[j].sd_m[1] * rr[j].sd_m[1] +
                                    rr[j].sd_m[2] * rr[j].sd_m[2]) / 3.0);
        sigma.setConstant(std::max(s, pg.float_sigma_floor_m));
      }
      if (graph.AddGnssPrior(static_cast<int64_t>(i), p_enu, sigma)) {
        quality = rr[j].quality;
        (quality == 1 ? priors_fixed : priors_float)++;
        Status st = graph.Optimize();
        if (!st.ok()) Warn(st.error().ToString());
        ++optimisations;
      }
    }
    const tdla::MapPose& p = graph.poses().at(static_cast<int64_t>(i));
    PosRecord rec;
    rec.time = f.time;
    rec.pos_ecef_m = frame.EnuToEcef(p.p_enu_m + p.q_enu_body * meta->lever_arm_m);
    rec.quality = quality;
    pos.push_back(rec);
  }
  const double fuse_s = Since(t0);

  Result<StagedOutput> out = StagedOutput::Begin(in.out);
  if (!out) return ReportError(out.error());
  PosHeaderInfo info;
  info.program = "canyon estimate -m lc";
  info.input_files = {(out_dir / "rtk" / "solution.pos").string(),
                      (out_dir / "lio" / "poses.csv").string()};
  info.pos_mode = "Loosely coupled RTK + LIO (pose graph)";
  nlohmann::json js;
  js["dataset"] = in.dataset;
  js["method"] = "lc";
  js["options"] = {{"graph_window_nodes", kLcGraphWindow},
                   {"fixed_sigma_m", pg.fixed_sigma_m},
                   {"float_sigma_floor_m", pg.float_sigma_floor_m},
                   {"rel_translation_sigma_m", pg.rel_translation_sigma_m},
                   {"rel_rotation_sigma_rad", pg.rel_rotation_sigma_rad}};
  js["frames"] = lio->size();
  js["rtk_solutions"] = rr.size();
  js["priors_fixed"] = priors_fixed;
  js["priors_float"] = priors_float;
  js["optimisations"] = optimisations;
  js["timings_s"] = {{"rtk", rtk_s}, {"lio", lio_s}, {"pose_graph", fuse_s}, {"total", Since(t_begin)}};
  Status w = WriteFileAtomic(out->Path("solution.pos"), FormatPosFile(info, pos));
  if (w.ok()) w = WriteFileAtomic(out->Path("run.json"), js.dump(2) + "\n");
  if (w.ok() && fs::exists(out_dir / "rtk" / "satellites.csv")) {
    w = CopyFile(out_dir / "rtk" / "satellites.csv", out->Path("satellites.csv"));
  }
  if (!w.ok()) return ReportError(w.error());
  Status c = out->Commit();
  if (!c) return ReportError(c.error());
  std::cout << "canyon estimate -m lc: " << pos.size() << " frames, " << priors_fixed
            << " fixed and " << priors_float << " float priors -> "
            << (out_dir / "solution.pos").string() << "\n";
  if (pos.empty()) return ReportError(Failure("no frame could be solved"));
  return 0;
}

// -m 3dla | 3dla-ne | 3dla-cl (estimator/tdla/tdla_run.h).
int RunTdla(const TdlaEstimateInputs& in) {
  if (in.dataset.empty()) {
    return ReportError(BadInput("-m " + in.method + " needs a DATASET folder (LiDAR, IMU, GNSS)"));
  }
  tdla::TdlaRunRequest req;
  req.method = in.method;
  req.dataset = in.dataset;
  req.out = in.out;
  req.rover = in.rover;
  req.base = in.base;
  req.navs = in.navs;
  req.base_pos = in.base_pos;
  req.init_pose = in.init_pose;
  req.lio_window = in.lio_window;
  req.lio_map_keyframes = in.lio_map_keyframes;
  req.max_duration_s = in.lio_max_duration_s;
  req.window.elevation_mask_deg = in.elevation_mask_deg;
  req.window.nlos.window_keyframes = in.pcm_window;
  req.window.nlos.cn0_margin_db = in.nlos_cn0_margin_db;
  req.window.nlos.cn0_only_margin_db = in.nlos_cn0_only_margin_db;
  req.window.vs.vs_weight = in.vs_weight;
  req.window.corrected_map = in.nlos_map != "drifted";
  req.window.weights.doppler_to_code_ratio = in.doppler_ratio;
  req.window.weights.code_to_phase_ratio = in.phase_ratio;
  req.window.weights.ambiguity_to_phase_ratio = in.ambiguity_ratio;
  req.window.nlos.flag_hold_s = in.nlos_hold_s;
  req.window.link_jump_gate_m = in.link_jump_gate_m;
  req.window.link_jump_suspends = in.link_jump != "restart";
  req.window.slips.threshold_cycles = in.td_threshold_cycles;
  req.window.map_offset = in.map_offset != "off";
  req.window.map_offset_drift_rate = in.map_offset == "drift" || in.map_offset == "drift-vehicle";
  req.window.drift_rate_vehicle_frame = in.map_offset == "drift-vehicle";
  req.window.max_code_residual_sigma = in.code_outlier_sigma;
  req.window.cold_fix_confirm_epochs = in.cold_fix_confirm;
  req.window.cold_fix_max_adop_cycles = in.cold_fix_max_adop;
  req.window.vs.map = *tdla::VsMapFromName(in.vs_map);  // checked in RunTdlaEstimate
  req.lidar_loss = *lio::RobustLossFromName(in.lidar_loss);  // checked in RunTdlaEstimate
  req.ground_patch_window = in.ground_patch_window;
  req.window.code_loss = *lio::RobustLossFromName(in.code_loss);
  req.window.partial_fix = in.partial_fix == "on";
  req.window.nlos.code_deweight_margin_db = in.code_cn0_margin_db;
  req.window.map_offset_rw_m_per_sqrt_m = in.offset_rw_horizontal;
  req.window.drift_rw_up_m_per_sqrt_m = in.offset_rw_up;
  req.window.min_epoch_code_pairs = in.min_code_pairs;
  req.window.vs.fixed_map_keyframes = in.vs_map_keyframes;
  req.window.hold_min_pairs = in.hold_min_pairs;
  req.window.cold_fix_min_ambiguities = in.cold_fix_min_pairs;
  auto r = tdla::RunTdlaOnDataset(req);
  if (!r.ok()) return ReportError(r.error());
  for (const std::string& w : r->warnings) Warn(w);
  std::cout << "canyon estimate -m " << in.method << ": " << r->frames << " frames, " << r->fixed
            << " fixed, " << r->float_ << " float, " << r->no_gnss << " without GNSS, "
            << r->realtime_factor << "x real time -> " << (fs::path(in.out) / "solution.pos").string()
            << "\n";
  return 0;
}

}  // namespace

int RunTdlaEstimate(const TdlaEstimateInputs& in) {
  if (in.nlos_map != "corrected" && in.nlos_map != "drifted") {
    return ReportError(BadInput("--nlos-map must be 'corrected' or 'drifted'"));
  }
  if (in.cold_fix_confirm < 1) return ReportError(BadInput("--cold-fix-confirm must be >= 1"));
  if (!std::isfinite(in.cold_fix_max_adop) || in.cold_fix_max_adop <= 0) {
    return ReportError(BadInput("--cold-fix-max-adop must be > 0 (cycles)"));
  }
  if (!tdla::VsMapFromName(in.vs_map)) {
    return ReportError(BadInput("--vs-map must be 'nlos', 'fixed' or 'lio'"));
  }
  if (!lio::RobustLossFromName(in.lidar_loss) || !lio::RobustLossFromName(in.code_loss)) {
    return ReportError(BadInput("--lidar-loss and --code-loss must be 'huber' or 'cauchy'"));
  }
  if (in.pcm_window < 1) return ReportError(BadInput("--pcm-window must be >= 1 keyframe"));
  if (in.partial_fix != "on" && in.partial_fix != "off") {
    return ReportError(BadInput("--partial-fix must be 'on' or 'off'"));
  }
  if (in.map_offset != "drift" && in.map_offset != "drift-vehicle" && in.map_offset != "on" &&
      in.map_offset != "off") {
    return ReportError(BadInput("--map-offset must be 'drift', 'drift-vehicle', 'on' or 'off'"));
  }
  if (!std::isfinite(in.code_outlier_sigma) || in.code_outlier_sigma < 0) {
    return ReportError(BadInput("--code-outlier-sigma must be >= 0 (0 = off)"));
  }
  if (!std::isfinite(in.doppler_ratio) || in.doppler_ratio <= 0) {
    return ReportError(BadInput("--doppler-ratio must be > 0"));
  }
  if (!std::isfinite(in.phase_ratio) || in.phase_ratio <= 0) {
    return ReportError(BadInput("--phase-ratio must be > 0"));
  }
  if (!std::isfinite(in.ambiguity_ratio) || in.ambiguity_ratio <= 0) {
    return ReportError(BadInput("--ambiguity-ratio must be > 0"));
  }
  if (!std::isfinite(in.vs_weight) || in.vs_weight < 0) {
    return ReportError(BadInput("--vs-weight must be >= 0"));
  }
  if (in.method == "lc") return RunLc(in);
  return RunTdla(in);
}

}  // namespace canyon::cli
