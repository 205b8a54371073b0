// DD pseudorange factor on the interpolated keyframe states (the paper's eqs. 5, 7, 9 with the
// bracketed geometry, 11-14 with the corrected interpolation weights):
//
//   r = ( rho_DD - [(r_r^s - r_e^s) - (r_r^w - r_e^w)] ) / sigma_code,
//   r_r^x = |p^x - p_r,t^EC| + Sagnac + c_x,   p_r,t^EC from interpolated_antenna.h,
// with c_x the rest of the modelled rover range (-c dt^x + troposphere), constant in the
// factor, and r_e^x the modelled base ranges. Parameter blocks: pose_k[7], pose_k+1[7], or one
// pose[7] (the epoch at a keyframe); with the map offset (interpolated_antenna.h) a third
// block offset_enu_m[3] is added to the antenna. Ceres stays in dd_code_factor.cc.
#pragma once

#include <Eigen/Core>

#include "estimator/tdla/interpolated_antenna.h"

namespace ceres {
class CostFunction;
}

namespace canyon::tdla {

struct DdSatellite {
  Eigen::Vector3d sat_ecef_m = Eigen::Vector3d::Zero();  // at the rover's transmit time
  double rover_range_correction_m = 0.0;  // modelled rover range minus geometric (+ Sagnac)
  double base_range_m = 0.0;              // modelled base range
};

struct DdCodeMeasurement {
  EpochLink link;
  DdSatellite s, w;        // w the master
  double dd_code_m = 0.0;  // (rho_r^s - rho_e^s) - (rho_r^w - rho_e^w)
  double sigma_m = 1.0;
};

// Two pose blocks (k, k+1) or, with `single_pose`, one block (alpha must then be 0).
ceres::CostFunction* CreateDdCodeFactor(const DdCodeMeasurement& m, bool single_pose = false);
// Blocks pose_k[7], pose_k+1[7], offset_enu_m[3] (the map-to-world offset).
ceres::CostFunction* CreateDdCodeFactorWithOffset(const DdCodeMeasurement& m);

// The same residual without Ceres (for tests and diagnostics); offset nullptr = zero.
double DdCodeResidual(const DdCodeMeasurement& m, const double* pose_k, const double* pose_k1,
                      const double* offset_enu_m = nullptr);

}  // namespace canyon::tdla
