#include "estimator/lio/lio_options.h"

#include <cmath>

namespace canyon::lio {

bool LioOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (window_keyframes < 2) return fail("window_keyframes must be >= 2");
  if (map_keyframes < 1) return fail("map_keyframes must be >= 1");
  if (!(keyframe_translation_m > 0) || !(keyframe_rotation_deg > 0) || !(keyframe_interval_s > 0)) {
    return fail("keyframe thresholds must be positive");
  }
  if (max_factor_features < 10) return fail("max_factor_features must be >= 10");
  if (max_map_features < max_factor_features) return fail("max_map_features must be >= max_factor_features");
  if (!(lidar_sigma_m > 0) || !(max_match_distance_m > 0)) return fail("LiDAR sigma and match distance must be positive");
  if (!(lidar_loss_scale > 0)) return fail("lidar_loss_scale must be positive");
  if (registration_rounds < 1 || solver_iterations < 1) return fail("rounds and iterations must be >= 1");
  if (!(max_imu_gap_s > 0)) return fail("max_imu_gap_s must be positive");
  if (!(init_position_sigma_m > 0) || !(init_rotation_sigma_rad > 0) || !(init_velocity_sigma_mps > 0) ||
      !(init_ba_sigma_mps2 > 0) || !(init_bg_sigma_radps > 0)) {
    return fail("initial prior sigmas must be positive");
  }
  if (!imu_noise.IsValid(why)) return false;
  if (!features.IsValid(why)) return false;
  if (!map.IsValid(why)) return false;
  return true;
}

}  // namespace canyon::lio
