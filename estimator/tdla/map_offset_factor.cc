#include "estimator/tdla/map_offset_factor.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <ceres/autodiff_cost_function.h>

namespace canyon::tdla {
namespace {

struct RandomWalk {
  explicit RandomWalk(const Eigen::Vector3d& sigma_m) : inv_sigma(sigma_m.cwiseInverse()) {}
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = (b[k] - a[k]) * T(inv_sigma(k));
    return true;
  }
  Eigen::Vector3d inv_sigma;
};

struct DriftStep {
  DriftStep(const Eigen::Vector3d& sigma_step_m, double distance_m, double sigma_rate,
            double yaw_rad)
      : inv_step(sigma_step_m.cwiseInverse()), d(distance_m), inv_rate(1.0 / sigma_rate),
        c(std::cos(yaw_rad)), s(std::sin(yaw_rad)) {}
  template <typename T>
  bool operator()(const T* delta_a, const T* rho_a, const T* delta_b, const T* rho_b, T* r) const {
    // rho_a turned by the yaw into ENU (identity at yaw 0).
    const T step[3] = {(T(c) * rho_a[0] - T(s) * rho_a[1]) * T(d),
                       (T(s) * rho_a[0] + T(c) * rho_a[1]) * T(d), rho_a[2] * T(d)};
    for (int k = 0; k < 3; ++k) {
      r[k] = (delta_b[k] - delta_a[k] - step[k]) * T(inv_step(k));
      r[3 + k] = (rho_b[k] - rho_a[k]) * T(inv_rate);
    }
    return true;
  }
  Eigen::Vector3d inv_step;
  double d, inv_rate, c, s;
};

struct Prior {
  Prior(const Eigen::Vector3d& d0, double sigma_m) : delta0(d0), inv_sigma(1.0 / sigma_m) {}
  template <typename T>
  bool operator()(const T* d, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = (d[k] - T(delta0(k))) * T(inv_sigma);
    return true;
  }
  Eigen::Vector3d delta0;
  double inv_sigma;
};

}  // namespace

ceres::CostFunction* CreateMapOffsetRandomWalkFactor(const Eigen::Vector3d& sigma_m) {
  return new ceres::AutoDiffCostFunction<RandomWalk, 3, 3, 3>(new RandomWalk(sigma_m));
}

ceres::CostFunction* CreateMapOffsetDriftFactor(const Eigen::Vector3d& sigma_step_m,
                                                double distance_m, double sigma_rate,
                                                double yaw_rad) {
  return new ceres::AutoDiffCostFunction<DriftStep, 6, 3, 3, 3, 3>(
      new DriftStep(sigma_step_m, distance_m, sigma_rate, yaw_rad));
}

Eigen::Vector3d MapOffsetDriftStepEnu(const double* rho, double distance_m, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return distance_m * Eigen::Vector3d(c * rho[0] - s * rho[1], s * rho[0] + c * rho[1], rho[2]);
}

double HeadingYawRad(const double* pose) {
  const Eigen::Quaterniond q(pose[6], pose[3], pose[4], pose[5]);
  const Eigen::Vector3d x = q.normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

ceres::CostFunction* CreateMapOffsetPriorFactor(const Eigen::Vector3d& delta0_enu_m, double sigma_m) {
  return new ceres::AutoDiffCostFunction<Prior, 3, 3>(new Prior(delta0_enu_m, sigma_m));
}

double MapOffsetRateStepSigma(double q_per_sqrt_m, double distance_m) {
  return std::max(1e-6, q_per_sqrt_m * std::sqrt(std::max(0.0, distance_m)));
}

double MapOffsetStepSigmaM(double q_m_per_sqrt_s, double dt_s, double q_m_per_sqrt_m,
                           double distance_m) {
  const double v = q_m_per_sqrt_s * q_m_per_sqrt_s * std::max(0.0, dt_s) +
                   q_m_per_sqrt_m * q_m_per_sqrt_m * std::max(0.0, distance_m);
  return std::max(1e-3, std::sqrt(v));
}

}  // namespace canyon::tdla
