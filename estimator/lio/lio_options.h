// Options of the LiDAR/IMU odometry (docs/lio.md). Plain struct with defaults, validated by
// IsValid before a run.
#pragma once

#include <string>

#include "estimator/lidar/lidar_extrinsic.h"
#include "estimator/lidar/local_map.h"
#include "estimator/lidar/plane_features.h"
#include "estimator/lio/imu_preintegration.h"
#include "estimator/lio/robust_loss.h"

namespace canyon::lio {

struct LioOptions {
  // Sliding window and keyframes.
  int window_keyframes = 10;                // keyframes in the optimisation window
  // Keyframes whose features form the local map (session 18: 100, was 30). At 1 m per keyframe
  // 30 kept 30-40 m of road; in urban_canyon_2 seed 3's 30 s outage the LIO then lagged 1.2-1.7
  // m/s (75 m after 165 s, LIO alone); with 100 it was 8 m off (docs/lio.md "Local map").
  int map_keyframes = 100;
  double keyframe_translation_m = 1.0;      // a sweep becomes a keyframe after this motion,
  double keyframe_rotation_deg = 5.0;       // or this rotation,
  double keyframe_interval_s = 0.5;         // or this time since the last keyframe
  // LiDAR factors.
  int max_factor_features = 300;            // point-to-plane factors per sweep (even subsample)
  int max_map_features = 1500;              // features a keyframe adds to the map (even subsample)
  double lidar_sigma_m = 0.05;              // point-to-plane sigma
  // Robust loss on the whitened residual (robust_loss.h). Cauchy since session 9: with Huber a
  // bus passing beside the car (up to 40 % of a sweep's returns) dragged urban_canyon_2's LIO
  // 7 m along the street in 3 s; docs/lio.md.
  RobustLoss lidar_loss = RobustLoss::kCauchy;
  double lidar_loss_scale = 1.0;
  // The registration rounds before the last solve with Huber at the same scale: Cauchy's weights
  // vanish for a frame that starts far off (after a bus or an outage), Huber still pulls it
  // back; the last round's Cauchy then drops what stays far.
  bool coarse_rounds_huber = true;
  double max_match_distance_m = 1.0;
  int registration_rounds = 2;              // correspondence searches per sweep
  int min_matches = 30;                     // fewer: the sweep only propagates the IMU
  int solver_iterations = 6;                // Ceres iterations per round
  // Ceres linear solver of the window: sparse normal Cholesky (the window Jacobian is block
  // sparse: a frame's point-to-plane rows touch only its own pose columns) or dense normal
  // Cholesky (forms the dense Jacobian: ~5x slower at 10 keyframes x 300 matches).
  bool sparse_linear_solver = true;
  // Planar features: 20 per ring sector (not the extractor's 40): fewer candidates to test for
  // planarity, most of which the 1500-feature map budget dropped anyway (docs/lio.md, measured
  // on urban_canyon_1; 15 let the box-room test drift 0.19 m in height, 20 keeps it at 2 cm).
  // The patch windows widen on the ground (the extractor's max_patch_half_window, 15;
  // --ground-patch-window; session 18, before it the fixed windows of 5 columns): with the fixed
  // ones ~30 of the 300 factors of a sweep were ground, and down a featureless street the LIO's
  // height and pitch wandered until its own map was a ramp that held the car back (test
  // LioCorridor.*; docs/lio.md "Ground patches").
  lidar::PlaneFeatureOptions features = [] {
    lidar::PlaneFeatureOptions f;
    f.max_per_sector = 20;
    return f;
  }();
  lidar::LocalMapOptions map;
  lidar::LidarExtrinsic extrinsic;
  // IMU.
  ImuNoise imu_noise;
  bool earth_rotation = true;               // remove the earth rate from the gyro
  double max_imu_gap_s = 0.05;              // a longer gap between samples is counted (held)
  double repropagate_ba_mps2 = 0.02;        // bias change that triggers a repropagation
  double repropagate_bg_radps = 2e-3;
  // Priors of the first keyframe (the given initial pose; velocity and biases looser).
  double init_position_sigma_m = 1e-3;
  double init_rotation_sigma_rad = 1e-4;
  double init_velocity_sigma_mps = 0.1;
  double init_ba_sigma_mps2 = 0.05;
  double init_bg_sigma_radps = 5e-3;

  bool IsValid(std::string* why) const;
};

}  // namespace canyon::lio
