// The LIO method on a dataset folder (what `canyon estimate DATASET -m lio` runs; docs/lio.md).
// Reads DATASET/imu.csv, DATASET/lidar/NNNNNN.bin (one at a time), meta.json (origin, GNSS
// lever arm, LiDAR extrinsic and time offset (core/dataset_meta.h; absent: the UrbanNav
// extrinsic and 0 s, with a warning), imu.earth_rotation when present) and the initial
// pose: `init_pose`, else the FIRST row of DATASET/truth/trajectory.csv (the paper initialises
// LIO from the first reference pose; no other truth is read). Writes through StagedOutput:
// OUT/solution.pos (antenna, Q 5: odometry has no GNSS quality class), OUT/poses.csv (body
// pose, velocity, biases per processed sweep) and OUT/run.json (counts, warnings, per-stage
// CPU timings, realtime_factor (wall) and realtime_factor_cpu). Errors: BadInput / NotFound for bad input, Failure when nothing
// could be processed.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "estimator/lio/lio_options.h"
#include "estimator/lio/robust_loss.h"

namespace canyon::lio {

struct LioRunRequest {
  std::string dataset;
  std::string out;
  std::string init_pose;  // "e,n,u,qw,qx,qy,qz[,ve,vn,vu]" (body, ENU of meta.json origin)
  int window_keyframes = 10;
  double max_duration_s = 0.0;  // 0: all sweeps
  RobustLoss lidar_loss = RobustLoss::kCauchy;  // --lidar-loss
  int ground_patch_window = LioOptions{}.features.max_patch_half_window;  // --ground-patch-window
  int map_keyframes = LioOptions{}.map_keyframes;  // --lio-map-keyframes
};

struct LioRunSummary {
  int sweep_files = 0, frames = 0, keyframes = 0;
  double estimate_s = 0.0, realtime_factor = 0.0;          // wall clock
  double estimate_cpu_s = 0.0, realtime_factor_cpu = 0.0;  // CPU time of the process
  std::vector<std::string> warnings;  // unreadable sweeps (also counted in run.json), meta.json
                                      // fallbacks (no LiDAR extrinsic / time offset)
};

Result<LioRunSummary> RunLioOnDataset(const LioRunRequest& request);

}  // namespace canyon::lio
