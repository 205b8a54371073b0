#include "estimator/rtk/dd_code_position.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "estimator/dd/dd_covariance.h"
#include "estimator/dd/dd_pseudorange.h"
#include "estimator/dd/master_selection.h"

namespace canyon {

std::optional<DdCodeSolution> SolveDdCodePosition(const Eigen::Vector3d& p_start,
                                                  const RtkOptions& options, SdEpoch* e) {
  Eigen::Vector3d p = p_start;
  const int n = static_cast<int>(e->obs.size());
  for (int iter = 0; iter < 10; ++iter) {
    UpdateRover(p, options, e);
    std::vector<bool> usable(n);
    std::vector<double> var(n);
    for (int i = 0; i < n; ++i) {
      usable[i] = e->above_mask[i] && e->obs[i].has_code() && !e->Excluded(i);
      var[i] = e->obs[i].var_code_m2;
    }
    const std::vector<DdPair> pairs = FormDdPairs(e->obs, usable, options.qzss_with_gps);
    const int m = static_cast<int>(pairs.size());
    if (m < 3) return std::nullopt;
    Eigen::MatrixXd H(m, 3);
    Eigen::VectorXd v(m);
    for (int k = 0; k < m; ++k) {
      const SdObservation& s = e->obs[pairs[k].sat];
      const SdObservation& w = e->obs[pairs[k].master];
      H.row(k) = DdGeometryJacobian(s, w);
      v(k) = DdPseudorangeResidual(s, w);
    }
    const Eigen::MatrixXd R = DdCovariance(pairs, var);
    Eigen::LLT<Eigen::MatrixXd> llt(R);
    if (llt.info() != Eigen::Success) return std::nullopt;
    const Eigen::MatrixXd W_H = llt.solve(H);
    const Eigen::Matrix3d N = H.transpose() * W_H;
    Eigen::LDLT<Eigen::Matrix3d> ldlt(N);
    if (ldlt.info() != Eigen::Success || std::abs(N.determinant()) < 1e-12) return std::nullopt;
    const Eigen::Vector3d dp = ldlt.solve(W_H.transpose() * v);
    p += dp;
    if (!p.allFinite()) return std::nullopt;
    if (dp.norm() < 1e-4) {
      UpdateRover(p, options, e);
      DdCodeSolution sol;
      sol.p_ecef_m = p;
      sol.num_pairs = m;
      const Eigen::Matrix3d G = (H.transpose() * H).inverse();
      sol.gdop = std::sqrt(G.trace());
      return sol;
    }
  }
  return std::nullopt;
}

}  // namespace canyon
