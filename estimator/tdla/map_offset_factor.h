// The map offset (our addition to the paper, docs/tdla.md "Map offset"): the LIO's poses live
// in its own point-cloud map, which drifts from the world frame the GNSS measures in. The
// window carries per frame a translation delta (ENU, m), p_world = p_map + delta, that the
// GNSS factors see (interpolated_antenna.h AntennaWorldEnu) and the LiDAR factors do not, so
// the LIO's drift shows up in delta instead of being absorbed by the float ambiguities.
// delta follows a random walk between frames, r = (delta_b - delta_a) / sigma_step, with
// sigma_step^2 = q_t^2 dt + q_d^2 d (dt the time, d the distance travelled between the frames:
// a LiDAR odometry drifts with the road it covers, and not while standing), and the first
// frame's delta has a prior. Ceres stays in map_offset_factor.cc.
//
// With a drift rate (session 12, TdlaWindowOptions::map_offset_drift_rate): a LiDAR odometry's
// drift is mostly a slow, steady slope per metre driven (on urban_canyon_1 the LIO alone rises
// 0.043 m/s whatever the heading; a pitch error of 0.3 deg at 8 m/s), not a random walk. Per
// frame a rate block rho[3] (ENU, m of offset per m driven) joins delta, and the step becomes
// an integrated random walk: r = [(delta_b - delta_a - rho_a d) / sigma_step;
// (rho_b - rho_a) / sigma_rate], sigma_rate = q_rho sqrt(d). The window then carries the slope
// the GNSS saw over minutes through stretches where it sees little (the vertical in a deep
// canyon, where every satellite left is high).
#pragma once

#include <Eigen/Core>

namespace ceres {
class CostFunction;
}

namespace canyon::tdla {

// Blocks delta_a[3], delta_b[3]; `sigma_m` the standard deviation of the step per ENU axis.
ceres::CostFunction* CreateMapOffsetRandomWalkFactor(const Eigen::Vector3d& sigma_m);

// Blocks delta_a[3], rho_a[3], delta_b[3], rho_b[3] (the drift-rate step above); sigma_step_m
// per ENU axis, distance_m driven between the frames, sigma_rate of the rate's step (m/m).
// With yaw_rad the rate lives in the vehicle's yawed frame (session 13): the step is
// d R_z(yaw) rho_a, R_z the rotation about up from that frame to ENU (yaw 0: rho in ENU). A
// LiDAR mounted a fraction of a degree off drifts sideways and up in the vehicle's frame, so
// the ENU direction of its drift turns with every corner; in the vehicle's frame it holds.
ceres::CostFunction* CreateMapOffsetDriftFactor(const Eigen::Vector3d& sigma_step_m,
                                                double distance_m, double sigma_rate,
                                                double yaw_rad = 0.0);

// The step the rate predicts, d R_z(yaw) rho (ENU, m).
Eigen::Vector3d MapOffsetDriftStepEnu(const double* rho, double distance_m, double yaw_rad);

// The yaw of a pose[7] (p, q x y z w): the angle of its body x axis from east, about up.
double HeadingYawRad(const double* pose);

// One block delta[3]: (delta - delta0) / sigma_m.
ceres::CostFunction* CreateMapOffsetPriorFactor(const Eigen::Vector3d& delta0_enu_m, double sigma_m);

// The standard deviation of the drift rate's step over distance_m (at least 1e-6 m/m).
double MapOffsetRateStepSigma(double q_per_sqrt_m, double distance_m);

// The standard deviation of the random-walk step (at least 1 mm).
double MapOffsetStepSigmaM(double q_m_per_sqrt_s, double dt_s, double q_m_per_sqrt_m,
                           double distance_m);

}  // namespace canyon::tdla
