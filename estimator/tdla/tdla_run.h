// The 3DLA methods on a dataset folder (`canyon estimate DATASET -m 3dla | 3dla-ne | 3dla-cl`,
// docs/tdla.md): the LIO (estimator/lio/) with the tightly coupled GNSS window
// (tdla_window.h) as its extension. Reads DATASET/meta.json (origin, lever arm, LiDAR
// extrinsic, base position), imu.csv, lidar/NNNNNN.bin, gnss/rover.obs, base.obs, nav.rnx (or
// the given files) and the initial pose as -m lio (--init-pose, else the first truth row).
// Writes through StagedOutput: solution.pos (antenna, Q 1 fixed, 2 float, 5 no GNSS in the
// window), satellites.csv (with nlos_flag), tdla_epochs.csv (per frame: quality, ratio, ADOP
// with and without the virtual satellites, NLOS, slips) and run.json (counts, warnings,
// per-stage timings, realtime_factor).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.h"
#include "estimator/lio/lio_options.h"
#include "estimator/tdla/tdla_window.h"

namespace canyon::tdla {

struct TdlaRunRequest {
  std::string method = "3dla-ne";  // 3dla, 3dla-ne, 3dla-cl (sets the switches below)
  std::string dataset, out;
  std::string rover, base;         // empty: DATASET/gnss/rover.obs, base.obs
  std::vector<std::string> navs;   // empty: DATASET/gnss/nav.rnx
  std::optional<Eigen::Vector3d> base_pos;
  std::string init_pose;
  int lio_window = 10;
  int lio_map_keyframes = lio::LioOptions{}.map_keyframes;  // --lio-map-keyframes
  double max_duration_s = 0.0;
  lio::RobustLoss lidar_loss = lio::RobustLoss::kCauchy;  // the LIO's point-to-plane factors
  int ground_patch_window = lio::LioOptions{}.features.max_patch_half_window;  // --ground-patch-window
  TdlaWindowOptions window;        // method, --pcm-window, --vs-weight, --nlos-map applied on top
};

struct TdlaRunSummary {
  int frames = 0, fixed = 0, float_ = 0, no_gnss = 0;
  double estimate_s = 0.0, realtime_factor = 0.0;
  std::vector<std::string> warnings;
};

// Sets the method's switches (nlos_exclusion, lidar_slip_detection) in `o`; false when unknown.
bool ApplyTdlaMethod(const std::string& method, TdlaWindowOptions* o);

Result<TdlaRunSummary> RunTdlaOnDataset(const TdlaRunRequest& request);

}  // namespace canyon::tdla
