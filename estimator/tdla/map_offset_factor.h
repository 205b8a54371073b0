// The map offset (our addition to the paper, docs/tdla.md "Map offset"): the LIO's poses live
// in its own point-cloud map, which drifts from the world frame the GNSS measures in. The
// window carries per frame a translation delta (ENU, m), p_world = p_map + delta, that the
// GNSS factors see (interpolated_antenna.h AntennaWorldEnu) and the LiDAR factors do not, so
// the LIO's drift shows up in delta instead of being absorbed by the float ambiguities.
// delta follows a random walk between frames, r = (delta_b - delta_a) / sigma_step, with
// sigma_step^2 = q_t^2 dt + q_d^2 d (dt the time, d the distance travelled between the frames:
// a LiDAR odometry drifts with the road it covers, and not while standing), and the first
// frame's delta has a prior. Ceres stays in map_offset_factor.cc.
#pragma once

#include <Eigen/Core>

namespace ceres {
class CostFunction;
}

namespace canyon::tdla {

// Blocks delta_a[3], delta_b[3]; `sigma_m` the standard deviation of the step (per axis).
ceres::CostFunction* CreateMapOffsetRandomWalkFactor(double sigma_m);

// One block delta[3]: (delta - delta0) / sigma_m.
ceres::CostFunction* CreateMapOffsetPriorFactor(const Eigen::Vector3d& delta0_enu_m, double sigma_m);

// The standard deviation of the random-walk step (at least 1 mm).
double MapOffsetStepSigmaM(double q_m_per_sqrt_s, double dt_s, double q_m_per_sqrt_m,
                           double distance_m);

}  // namespace canyon::tdla
