#include "estimator/tdla/code_reanchor.h"

#include <cmath>

#include <Eigen/Dense>

namespace canyon::tdla {

std::optional<Eigen::Vector3d> CodeOffsetCorrection(const std::vector<DdCodeMeasurement>& codes,
                                                    const double* pose_k, const double* pose_k1,
                                                    const double* offset_enu_m,
                                                    const CodeReanchorOptions& o) {
  const int n = static_cast<int>(codes.size());
  if (n < o.min_pairs) return std::nullopt;
  const Eigen::Vector3d d0 =
      offset_enu_m ? Eigen::Vector3d(offset_enu_m[0], offset_enu_m[1], offset_enu_m[2])
                   : Eigen::Vector3d::Zero();
  auto residuals = [&](const Eigen::Vector3d& d) {  // whitened, at offset d
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i) r[i] = DdCodeResidual(codes[i], pose_k, pose_k1, d.data());
    return r;
  };
  int beyond = 0;
  const std::vector<double> r0 = residuals(d0);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(r0[i])) return std::nullopt;
    beyond += std::abs(r0[i] * codes[i].sigma_m) > o.gate_m ? 1 : 0;
  }
  if (3 * beyond < n) return std::nullopt;
  // Gauss-Newton with Cauchy weights; the residual is affine in the offset up to the
  // line-of-sight change (tens of metres against 20 000 km), so a 1 m central difference is exact
  // enough and the iteration converges in two or three steps.
  Eigen::Vector3d d = d0;
  // Annealed: the wide scale first (from tens of metres off every code is an "outlier"), then
  // 1 sigma, which leaves the long NLOS codes out for good.
  for (double c : {o.cauchy_sigmas, 1.0}) {
    for (int it = 0; it < o.max_iterations; ++it) {
      const std::vector<double> r = residuals(d);
      Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      std::vector<Eigen::Vector3d> J(n);
      for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d dp = d, dm = d;
        dp[a] += 0.5;
        dm[a] -= 0.5;
        const std::vector<double> rp = residuals(dp), rm = residuals(dm);
        for (int i = 0; i < n; ++i) J[i][a] = rp[i] - rm[i];
      }
      for (int i = 0; i < n; ++i) {
        const double u = r[i] / c;
        const double w = 1.0 / (1.0 + u * u);
        H += w * J[i] * J[i].transpose();
        g += w * J[i] * r[i];
      }
      Eigen::LDLT<Eigen::Matrix3d> ldlt(H);
      if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-9)) return std::nullopt;
      const Eigen::Vector3d step = -ldlt.solve(g);
      if (!step.allFinite()) return std::nullopt;
      d += step;
      if (step.norm() < 0.01) break;
    }
  }
  int inliers = 0;
  for (double r : residuals(d)) inliers += std::abs(r) < o.max_inlier_sigmas ? 1 : 0;
  if (inliers < o.min_inlier_fraction * n) return std::nullopt;
  if (!((d - d0).norm() >= o.min_shift_m)) return std::nullopt;  // the window can do that itself
  return Eigen::Vector3d(d - d0);
}

}  // namespace canyon::tdla
