// LiDAR-landmark virtual satellite (VS) factor (the paper's Sec. III-C-5, eqs. 21-23).
//
// A planar feature p^l of keyframe k, matched to a plane of the local feature map (normal n,
// a point p_a on it, from three map points a, b, c: n = (a - b) x (a - c) / |...|, the intended
// form of the garbled eq. 21), gives
//   r = sqrt(w) (p_k^EN - p_a) . n / sigma_L,   p_k^EN = R_enu_body (R_bl p^l + t_bl) + p_b,k
// (eq. 22), one pose[7] block (or pose and map offset, below). w is the balancing weight of
// vs_balance.h. Autodiff; Ceres stays in virtual_satellite_factor.cc.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ceres {
class CostFunction;
}

namespace canyon::tdla {

struct VirtualSatellite {
  Eigen::Vector3d p_lidar_m = Eigen::Vector3d::Zero();  // feature point, LiDAR frame
  Eigen::Vector3d p_a_enu_m = Eigen::Vector3d::Zero();  // a point of the map plane
  Eigen::Vector3d n_enu = Eigen::Vector3d::UnitZ();     // unit plane normal
};

// The plane through three map points (eq. 21's intended reading). False when degenerate.
bool PlaneFromThreePoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, VirtualSatellite* vs);

struct LidarToBody {
  Eigen::Quaterniond q_body_lidar = Eigen::Quaterniond::Identity();
  Eigen::Vector3d t_body_lidar_m = Eigen::Vector3d::Zero();
};

// sigma_m is the plane sigma sigma_L, weight the balancing weight w (>= 0).
ceres::CostFunction* CreateVirtualSatelliteFactor(const VirtualSatellite& vs,
                                                  const LidarToBody& extrinsic, double sigma_m,
                                                  double weight);

// offset == nullptr: the residual of CreateVirtualSatelliteFactor; else of the world variant.
double VirtualSatelliteResidual(const VirtualSatellite& vs, const LidarToBody& extrinsic,
                                double sigma_m, double weight, const double* pose,
                                const double* offset = nullptr);

// The same on the world pose, for planes of a world-frame map (the drift-free NLOS map):
//   p_k^EN = R_enu_body (R_bl p^l + t_bl) + p_b,k + delta_k,
// delta_k the frame's map offset (map_offset_factor.h). Blocks pose[7], delta[3].
ceres::CostFunction* CreateWorldVirtualSatelliteFactor(const VirtualSatellite& vs,
                                                       const LidarToBody& extrinsic,
                                                       double sigma_m, double weight);

}  // namespace canyon::tdla
