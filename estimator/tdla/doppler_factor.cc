#include "estimator/tdla/doppler_factor.h"

#include <ceres/cost_function.h>
#include <ceres/jet.h>

namespace canyon::tdla {
namespace {

constexpr double kC = 299792458.0;
constexpr double kOmegaE = 7.2921151467e-5;

template <typename T>
T Residual(const DopplerMeasurement& m, const T* pose_k, const T* pose_k1, const T* sb_k,
           const T* sb_k1, const T* drift) {
  using V3 = Eigen::Matrix<T, 3, 1>;
  const V3 p = EnuToEcef(AntennaEnu(pose_k, pose_k1, m.link), m.link);
  Eigen::Map<const V3> va(sb_k), vb(sb_k1);
  const Eigen::Quaternion<T> q = InterpolatedRotation(pose_k, pose_k1, m.link.alpha);
  const V3 lever_vel = q * m.omega_body_radps.cross(m.link.lever_arm_body_m).cast<T>();
  const V3 v_enu = T(1.0 - m.link.alpha) * va + T(m.link.alpha) * vb + lever_vel;
  const V3 v = m.link.R_enu_to_ecef.cast<T>() * v_enu;
  const V3 ps = m.sat_ecef_m.cast<T>();
  const V3 vs = m.sat_vel_ecef_mps.cast<T>();
  const V3 d = ps - p;
  const V3 e = d / d.norm();
  const T sagnac_rate = T(kOmegaE / kC) * (vs.x() * p.y() + ps.x() * v.y() -
                                           vs.y() * p.x() - ps.y() * v.x());
  const T rdot = e.dot(vs - v) + sagnac_rate + drift[0] - T(kC * m.sat_clock_drift_s_per_s);
  return (T(-m.wavelength_m * m.doppler_hz) - rdot) / T(m.sigma_mps);
}

// d r / d v_r^EN at the poses (r is linear in the velocities and the drift): the Sagnac rate
// and e^T v parts, rotated to ENU.
Eigen::Vector3d VelocityGradient(const DopplerMeasurement& m, const double* pose_k,
                                 const double* pose_k1) {
  const Eigen::Vector3d p = EnuToEcef(AntennaEnu(pose_k, pose_k1, m.link), m.link);
  const Eigen::Vector3d ps = m.sat_ecef_m;
  const Eigen::Vector3d e = (ps - p).normalized();
  const Eigen::Vector3d drdot_dv = -e + (kOmegaE / kC) * Eigen::Vector3d(-ps.y(), ps.x(), 0.0);
  return -(m.link.R_enu_to_ecef.transpose() * drdot_dv) / m.sigma_mps;
}

// Autodiff on the poses only (Jet of 14 or 7: the position enters through e and the Sagnac
// term, the rotation through the lever arm); the velocity and drift columns in closed form.
// A Jet over all 33 parameters was the most expensive factor of the window (session 8).
class DopplerCost : public ceres::CostFunction {
 public:
  DopplerCost(const DopplerMeasurement& m, bool single_state) : m_(m), single_(single_state) {
    set_num_residuals(1);
    if (single_) {
      *mutable_parameter_block_sizes() = {7, 9, 1};
    } else {
      *mutable_parameter_block_sizes() = {7, 7, 9, 9, 1};
    }
  }
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    const double* pk = x[0];
    const double* pk1 = single_ ? x[0] : x[1];
    const double* sbk = single_ ? x[1] : x[2];
    const double* sbk1 = single_ ? x[1] : x[3];
    const double* drift = single_ ? x[2] : x[4];
    if (J == nullptr) {
      r[0] = Residual(m_, pk, pk1, sbk, sbk1, drift);
      return true;
    }
    using Jet = ceres::Jet<double, 14>;
    Jet a[7], b[7], va[3], vb[3], d(drift[0]);
    for (int i = 0; i < 7; ++i) {
      a[i] = Jet(pk[i], i);
      b[i] = single_ ? a[i] : Jet(pk1[i], 7 + i);
    }
    for (int i = 0; i < 3; ++i) {
      va[i] = Jet(sbk[i]);
      vb[i] = Jet(sbk1[i]);
    }
    const Jet rj = Residual(m_, a, b, va, vb, &d);
    r[0] = rj.a;
    const Eigen::Vector3d g = VelocityGradient(m_, pk, pk1);
    auto velocity_block = [&](double* j, double weight) {
      if (j == nullptr) return;
      for (int i = 0; i < 9; ++i) j[i] = i < 3 ? weight * g(i) : 0.0;
    };
    if (J[0] != nullptr) {
      for (int i = 0; i < 7; ++i) J[0][i] = rj.v[i];
    }
    if (single_) {
      velocity_block(J[1], 1.0);
      if (J[2] != nullptr) J[2][0] = -1.0 / m_.sigma_mps;
      return true;
    }
    if (J[1] != nullptr) {
      for (int i = 0; i < 7; ++i) J[1][i] = rj.v[7 + i];
    }
    velocity_block(J[2], 1.0 - m_.link.alpha);
    velocity_block(J[3], m_.link.alpha);
    if (J[4] != nullptr) J[4][0] = -1.0 / m_.sigma_mps;
    return true;
  }

 private:
  DopplerMeasurement m_;
  bool single_;
};

}  // namespace

ceres::CostFunction* CreateDopplerFactor(const DopplerMeasurement& m, bool single_state) {
  return new DopplerCost(m, single_state);
}

double DopplerResidual(const DopplerMeasurement& m, const double* pose_k, const double* pose_k1,
                       const double* speed_bias_k, const double* speed_bias_k1,
                       double clock_drift_mps) {
  return Residual(m, pose_k, pose_k1, speed_bias_k, speed_bias_k1, &clock_drift_mps);
}

}  // namespace canyon::tdla
