// The receiver antenna at a GNSS epoch t between keyframes k and k+1, templated for Ceres
// autodiff (include only from factor .cc files; it needs no Ceres header itself).
//
// Position (the paper's eq. 14 with the weights the right way round, alpha = (t - t_k) /
// (t_{k+1} - t_k)):   p_b,t = (1 - alpha) p_b,k + alpha p_b,k+1.
// Rotation: normalised linear interpolation of the two quaternions (sign-aligned); between
// keyframes 0.1 s apart it differs from slerp by far less than a lever arm's millimetre.
// Lever arm (eq. 13): p_r,t = p_b,t + R_enu_body,t l_body. ECEF (eqs. 11-12):
// p^EC = R_enu_to_ecef p^EN + p_o^EC.
// Pose blocks are the keyframe layout (estimator/lio/keyframe_state.h): p (3), q x y z w (4).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace canyon::tdla {

// The fixed data every interpolated GNSS factor carries.
struct EpochLink {
  double alpha = 0.0;  // (t - t_k) / (t_{k+1} - t_k), in [0, 1]
  Eigen::Vector3d lever_arm_body_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_enu_to_ecef = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin_ecef_m = Eigen::Vector3d::Zero();
};

template <typename T>
Eigen::Quaternion<T> InterpolatedRotation(const T* pose_k, const T* pose_k1, double alpha) {
  Eigen::Map<const Eigen::Quaternion<T>> qa(pose_k + 3);
  Eigen::Map<const Eigen::Quaternion<T>> qb(pose_k1 + 3);
  const T dot = qa.coeffs().dot(qb.coeffs());
  const T sign = dot < T(0) ? T(-1) : T(1);
  Eigen::Matrix<T, 4, 1> c = T(1.0 - alpha) * qa.coeffs() + T(alpha) * sign * qb.coeffs();
  c /= c.norm();
  return Eigen::Quaternion<T>(c(3), c(0), c(1), c(2));
}

// Antenna in ENU at t. pose_k1 may equal pose_k (then alpha is ignored).
template <typename T>
Eigen::Matrix<T, 3, 1> AntennaEnu(const T* pose_k, const T* pose_k1, const EpochLink& link) {
  Eigen::Map<const Eigen::Matrix<T, 3, 1>> pa(pose_k), pb(pose_k1);
  const Eigen::Matrix<T, 3, 1> p = T(1.0 - link.alpha) * pa + T(link.alpha) * pb;
  const Eigen::Quaternion<T> q = InterpolatedRotation(pose_k, pose_k1, link.alpha);
  return p + q * link.lever_arm_body_m.cast<T>();
}

// The antenna in the world (GNSS) frame: the poses live in the LIO's map frame, which drifts
// from the world by the slowly varying map offset delta (ENU, m): p_world = p_map + delta.
// `offset` nullptr = no offset state (delta = 0).
template <typename T>
Eigen::Matrix<T, 3, 1> AntennaWorldEnu(const T* pose_k, const T* pose_k1, const T* offset,
                                       const EpochLink& link) {
  Eigen::Matrix<T, 3, 1> p = AntennaEnu(pose_k, pose_k1, link);
  if (offset != nullptr) p += Eigen::Map<const Eigen::Matrix<T, 3, 1>>(offset);
  return p;
}

template <typename T>
Eigen::Matrix<T, 3, 1> EnuToEcef(const Eigen::Matrix<T, 3, 1>& p_enu, const EpochLink& link) {
  return link.R_enu_to_ecef.cast<T>() * p_enu + link.origin_ecef_m.cast<T>();
}

// Geometric range with the Sagnac term (as estimator/rtk/range_model.h), plus a constant
// `correction_m` (the rest of the modelled range: -c dt^s + troposphere at the linearisation).
template <typename T>
T ModelledRange(const Eigen::Matrix<T, 3, 1>& p_rcv_ecef, const Eigen::Vector3d& sat_ecef_m,
                double correction_m) {
  constexpr double kOmegaE = 7.2921151467e-5, kC = 299792458.0;
  const Eigen::Matrix<T, 3, 1> d = sat_ecef_m.cast<T>() - p_rcv_ecef;
  const T sagnac = T(kOmegaE / kC) * (T(sat_ecef_m.x()) * p_rcv_ecef.y() -
                                      T(sat_ecef_m.y()) * p_rcv_ecef.x());
  return d.norm() + sagnac + T(correction_m);
}

// The bracketed DD geometry [(r_r^s - r_e^s) - (r_r^w - r_e^w)] of a DD code or carrier
// measurement `m` (fields link, s, w: satellite ECEF, rover range correction, modelled base
// range) at the interpolated antenna, moved by the map offset when `offset` is not nullptr.
template <typename M, typename T>
T DdRangeGeometry(const M& m, const T* pose_k, const T* pose_k1, const T* offset) {
  const Eigen::Matrix<T, 3, 1> p = EnuToEcef(AntennaWorldEnu(pose_k, pose_k1, offset, m.link), m.link);
  const T rs = ModelledRange(p, m.s.sat_ecef_m, m.s.rover_range_correction_m);
  const T rw = ModelledRange(p, m.w.sat_ecef_m, m.w.rover_range_correction_m);
  return (rs - T(m.s.base_range_m)) - (rw - T(m.w.base_range_m));
}

}  // namespace canyon::tdla
