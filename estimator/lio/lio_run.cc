#include "estimator/lio/lio_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/dataset_meta.h"
#include "core/geodesy.h"
#include "core/imu/gravity.h"
#include "core/imu/imu_csv.h"
#include "core/lidar/sweep_file.h"
#include "core/solution/pos_file.h"
#include "core/staged_output.h"
#include "core/trajectory.h"
#include "estimator/lidar/scan_cloud.h"
#include "estimator/lio/lio_dataset.h"
#include "estimator/lio/lio_estimator.h"

namespace canyon::lio {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of this process (s): the real-time factor on one core of a shared machine.
double CpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

Result<LioRunSummary> RunLioOnDataset(const LioRunRequest& in) {
  LioRunSummary summary;
  const auto t_begin = Clock::now();
  const fs::path d(in.dataset);
  if (in.dataset.empty() || !fs::is_directory(d)) return Result<LioRunSummary>(NotFound("dataset folder not found", in.dataset));
  auto meta = ReadLioDatasetMeta(d);
  if (!meta.ok()) return Result<LioRunSummary>(meta.error());
  LioOptions opt;
  opt.window_keyframes = in.window_keyframes;
  opt.lidar_loss = in.lidar_loss;
  opt.features.max_patch_half_window = in.ground_patch_window;
  opt.map_keyframes = in.map_keyframes;
  opt.extrinsic = meta->Extrinsic();
  const std::string extrinsic_source =
      meta->lidar.has_extrinsic ? "meta.json" : "default (UrbanNav: R = I, p = [0, 0, 0.28] m)";
  for (const std::string& w : meta->FallbackWarnings()) summary.warnings.push_back(w);
  const int64_t time_offset_ns = meta->LidarTimeOffsetNs();
  opt.earth_rotation = meta->earth_rotation;
  std::string why;
  if (!opt.IsValid(&why)) return Result<LioRunSummary>(BadInput("lio options: " + why));

  auto t0 = Clock::now();
  auto imu = imu::ReadImuCsv((d / "imu.csv").string());
  if (!imu.ok()) return Result<LioRunSummary>(imu.error());
  if (imu->size() < 2) return Result<LioRunSummary>(BadInput("imu.csv has fewer than 2 samples", (d / "imu.csv").string()));
  const double read_imu_s = Since(t0);

  // Initial state: --init-pose at the first IMU sample, else the first truth row.
  std::string init_source;
  auto init_r = InitialState(d, in.init_pose, imu->front().time, &init_source);
  if (!init_r.ok()) return Result<LioRunSummary>(init_r.error());
  const KeyframeState init = *init_r;
  const LocalFrame frame(meta->origin);
  const Eigen::Vector3d g = imu::GravityInEnu(frame, init.p_enu_m());
  LioEstimator est(opt, std::move(*imu), g, imu::EarthRateInEnu(frame));
  est.Initialize(init);

  const auto files = SweepFiles(d / "lidar");
  if (files.empty()) return Result<LioRunSummary>(NotFound("no LiDAR sweeps", (d / "lidar").string()));
  int unreadable = 0;
  double read_sweeps_s = 0.0;
  std::vector<LioFrame> frames;
  const auto t_est = Clock::now();
  const double cpu_est = CpuNow();
  int64_t first_ns = 0;
  for (const fs::path& f : files) {
    const double c0 = CpuNow();
    auto sweep = lidar::ReadSweepFile(f);
    if (!sweep.ok()) {
      summary.warnings.push_back("skipping sweep: " + sweep.error().ToString());
      ++unreadable;
      read_sweeps_s += CpuNow() - c0;
      continue;
    }
    if (first_ns == 0) first_ns = sweep->start_gpst_ns;
    if (in.max_duration_s > 0 && (sweep->start_gpst_ns - first_ns) * 1e-9 > in.max_duration_s) break;
    lidar::ScanCloud cloud = lidar::FromSweep(*sweep);
    cloud.start_gpst_ns -= time_offset_ns;  // LiDAR clock -> GPST
    read_sweeps_s += CpuNow() - c0;
    auto r = est.ProcessSweep(std::move(cloud));
    if (r) frames.push_back(*r);
  }
  const double estimate_s = Since(t_est);
  const double estimate_cpu_s = CpuNow() - cpu_est;
  const LioStats& st = est.stats();

  t0 = Clock::now();
  std::vector<PosRecord> pos;
  std::ostringstream poses;
  poses << "week,tow,e,n,u,qw,qx,qy,qz,ve,vn,vu,bax,bay,baz,bgx,bgy,bgz,keyframe,features,matches\n";
  char buf[512];
  for (const LioFrame& fr : frames) {
    const Eigen::Vector3d p_ant = fr.state.p_enu_m() + fr.state.q_enu_body() * meta->lever_arm_m;
    PosRecord p;
    p.time = fr.time;
    p.pos_ecef_m = frame.EnuToEcef(p_ant);
    p.quality = static_cast<int>(SolutionQuality::kSingle);
    pos.push_back(p);
    const auto& q = fr.state.q_enu_body();
    const auto& v = fr.state.v_enu_mps();
    const auto& ba = fr.state.ba_mps2();
    const auto& bg = fr.state.bg_radps();
    std::snprintf(buf, sizeof(buf),
                  "%d,%.3f,%.4f,%.4f,%.4f,%.9f,%.9f,%.9f,%.9f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f,%d,%d,%d\n",
                  fr.time.week(), fr.time.tow_s(), fr.state.p_enu_m().x(), fr.state.p_enu_m().y(),
                  fr.state.p_enu_m().z(), q.w(), q.x(), q.y(), q.z(), v.x(), v.y(), v.z(), ba.x(),
                  ba.y(), ba.z(), bg.x(), bg.y(), bg.z(), fr.keyframe ? 1 : 0, fr.features, fr.matches);
    poses << buf;
  }
  PosHeaderInfo info;
  info.program = "canyon estimate -m lio";
  info.input_files = {(d / "imu.csv").string(), (d / "lidar").string()};
  info.pos_mode = "LIO (LiDAR/IMU odometry; Q 5 = no GNSS)";
  info.navi_sys = "none";
  info.iono = "none";
  info.tropo = "none";

  Result<StagedOutput> out = StagedOutput::Begin(in.out);
  if (!out) return Result<LioRunSummary>(out.error());
  const double duration_s = frames.empty() ? 0.0 : frames.back().time - frames.front().time + 0.1;
  nlohmann::json j;
  j["dataset"] = in.dataset;
  j["method"] = "lio";
  j["initial_pose"] = init_source;
  j["extrinsic"] = extrinsic_source;
  j["lidar_time_offset_s"] = meta->lidar.time_offset_s;
  j["options"] = {{"window_keyframes", opt.window_keyframes}, {"map_keyframes", opt.map_keyframes},
                  {"keyframe_translation_m", opt.keyframe_translation_m},
                  {"keyframe_rotation_deg", opt.keyframe_rotation_deg},
                  {"keyframe_interval_s", opt.keyframe_interval_s},
                  {"max_factor_features", opt.max_factor_features}, {"lidar_sigma_m", opt.lidar_sigma_m},
                  {"lidar_loss", RobustLossName(opt.lidar_loss)},
                  {"ground_patch_window", opt.features.max_patch_half_window},
                  {"coarse_rounds_huber", opt.coarse_rounds_huber},
                  {"registration_rounds", opt.registration_rounds},
                  {"earth_rotation", opt.earth_rotation}};
  j["sweep_files"] = files.size();
  j["sweeps"] = st.sweeps;
  j["frames"] = frames.size();
  j["keyframes"] = st.keyframes;
  j["marginalisations"] = st.marginalisations;
  j["repropagations"] = st.repropagations;
  j["warnings"] = {{"unreadable_sweeps", unreadable},
                   {"empty_sweeps", st.skipped_empty_sweeps},
                   {"nan_points_dropped", st.nan_points_dropped},
                   {"backwards_sweeps", st.skipped_backwards_sweeps},
                   {"sweeps_without_imu", st.skipped_sweeps_without_imu},
                   {"imu_backwards_samples", st.imu_backwards_samples},
                   {"imu_nonfinite_samples", st.imu_nonfinite_samples},
                   {"imu_gaps", st.imu_gaps},
                   {"imu_only_frames", st.imu_only_frames}};
  const double write_s = Since(t0);
  j["timings_s"] = {{"read_imu", read_imu_s}, {"read_sweeps", read_sweeps_s},
                    {"deskew", st.deskew_s}, {"features", st.features_s},
                    {"correspondences", st.correspondences_s}, {"optimisation", st.optimisation_s},
                    {"marginalisation", st.marginalisation_s}, {"map", st.map_s},
                    {"estimate_total", estimate_s}, {"estimate_total_cpu", estimate_cpu_s},
                    {"write", write_s}, {"total", Since(t_begin)}};
  j["data_duration_s"] = duration_s;
  j["realtime_factor"] = estimate_s > 0 ? duration_s / estimate_s : 0.0;  // wall clock
  j["estimate_cpu_s"] = estimate_cpu_s;
  j["realtime_factor_cpu"] = estimate_cpu_s > 0 ? duration_s / estimate_cpu_s : 0.0;
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"solution.pos", FormatPosFile(info, pos)},
                                   {"poses.csv", poses.str()},
                                   {"run.json", j.dump(2) + "\n"}}) {
    Status w = WriteFileAtomic(out->Path(name), text);
    if (!w) return Result<LioRunSummary>(w.error());
  }
  Status c = out->Commit();
  if (!c) return Result<LioRunSummary>(c.error());
  summary.sweep_files = static_cast<int>(files.size());
  summary.frames = static_cast<int>(frames.size());
  summary.keyframes = st.keyframes;
  summary.estimate_s = estimate_s;
  summary.realtime_factor = estimate_s > 0 ? duration_s / estimate_s : 0.0;
  summary.estimate_cpu_s = estimate_cpu_s;
  summary.realtime_factor_cpu = estimate_cpu_s > 0 ? duration_s / estimate_cpu_s : 0.0;
  if (frames.empty()) return Failure("no sweep could be processed");
  return summary;
}

}  // namespace canyon::lio
