#include "estimator/tdla/virtual_satellite_factor.h"

#include <cmath>

#include <ceres/autodiff_cost_function.h>

namespace canyon::tdla {
namespace {

struct VsCost {
  VsCost(const VirtualSatellite& vs, const LidarToBody& x, double sigma_m, double weight)
      : p_body_(x.q_body_lidar * vs.p_lidar_m + x.t_body_lidar_m),
        p_a_(vs.p_a_enu_m),
        n_(vs.n_enu),
        scale_(std::sqrt(weight) / sigma_m) {}
  template <typename T>
  bool operator()(const T* pose, T* r) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p(pose);
    Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    const Eigen::Matrix<T, 3, 1> pw = q * p_body_.cast<T>() + p;
    r[0] = T(scale_) * (pw - p_a_.cast<T>()).dot(n_.cast<T>());
    return true;
  }
  // The world variant: the point moved by the frame's map offset.
  template <typename T>
  bool operator()(const T* pose, const T* offset, T* r) const {
    T map_r;
    (*this)(pose, &map_r);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> delta(offset);
    r[0] = map_r + T(scale_) * delta.dot(n_.cast<T>());
    return true;
  }
  Eigen::Vector3d p_body_, p_a_, n_;
  double scale_;
};

}  // namespace

bool PlaneFromThreePoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, VirtualSatellite* vs) {
  const Eigen::Vector3d n = (a - b).cross(a - c);
  const double len = n.norm();
  if (!(len > 1e-12 * std::max(1.0, (a - b).squaredNorm()))) return false;
  vs->n_enu = n / len;
  vs->p_a_enu_m = a;
  return true;
}

ceres::CostFunction* CreateVirtualSatelliteFactor(const VirtualSatellite& vs,
                                                  const LidarToBody& extrinsic, double sigma_m,
                                                  double weight) {
  return new ceres::AutoDiffCostFunction<VsCost, 1, 7>(new VsCost(vs, extrinsic, sigma_m, weight));
}

ceres::CostFunction* CreateWorldVirtualSatelliteFactor(const VirtualSatellite& vs,
                                                       const LidarToBody& extrinsic,
                                                       double sigma_m, double weight) {
  return new ceres::AutoDiffCostFunction<VsCost, 1, 7, 3>(new VsCost(vs, extrinsic, sigma_m, weight));
}

double VirtualSatelliteResidual(const VirtualSatellite& vs, const LidarToBody& extrinsic,
                                double sigma_m, double weight, const double* pose,
                                const double* offset) {
  VsCost c(vs, extrinsic, sigma_m, weight);
  double r = 0.0;
  if (offset == nullptr) {
    c(pose, &r);
  } else {
    c(pose, offset, &r);
  }
  return r;
}

}  // namespace canyon::tdla
