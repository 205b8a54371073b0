// `canyon estimate DATASET -m lio -o OUT`: the LiDAR/IMU odometry (docs/lio.md).
// The work is estimator/lio/lio_run.h; this maps its errors to exit codes.
// extrinsic when present) and the initial pose: --init-pose, else the FIRST row of
// DATASET/truth/trajectory.csv (the paper initialises LIO from the first reference pose; only
// that row is read). Writes OUT/solution.pos (antenna, Q 5: LIO has no GNSS quality class),
// OUT/poses.csv (body pose, velocity, biases per sweep) and OUT/run.json (counts, warnings,
// per-stage timings).
#pragma once

#include <string>

#include "estimator/lio/lio_options.h"

namespace canyon::cli {

struct LioEstimateInputs {
  std::string dataset;
  std::string out;
  std::string init_pose;  // "e,n,u,qw,qx,qy,qz[,ve,vn,vu]" (body, ENU of meta.json origin)
  int window_keyframes = 10;
  double max_duration_s = 0.0;  // 0: all sweeps
  std::string lidar_loss = "cauchy";  // --lidar-loss huber | cauchy
  int ground_patch_window = lio::LioOptions{}.features.max_patch_half_window;  // --ground-patch-window
  int map_keyframes = lio::LioOptions{}.map_keyframes;  // --lio-map-keyframes
};

// Exit code: 0 done, 1 job failed, 2 bad input.
int RunLioEstimate(const LioEstimateInputs& in);

}  // namespace canyon::cli
