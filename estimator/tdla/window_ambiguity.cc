#include "estimator/tdla/window_ambiguity.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Cholesky>

namespace canyon::tdla {
namespace {

struct Split {
  std::vector<int> x;
  Eigen::MatrixXd Hxx, Hxn, Hnn;
};

Result<Split> SplitInformation(const Eigen::MatrixXd& H, const std::vector<int>& amb) {
  const int n = static_cast<int>(H.rows());
  if (H.cols() != n) return BadInput("information matrix is not square");
  std::vector<bool> is_amb(n, false);
  for (int i : amb) {
    if (i < 0 || i >= n || is_amb[i]) return BadInput("ambiguity column out of range or repeated");
    is_amb[i] = true;
  }
  Split s;
  for (int i = 0; i < n; ++i) {
    if (!is_amb[i]) s.x.push_back(i);
  }
  const int nx = static_cast<int>(s.x.size()), na = static_cast<int>(amb.size());
  s.Hxx.resize(nx, nx);
  s.Hxn.resize(nx, na);
  s.Hnn.resize(na, na);
  for (int r = 0; r < nx; ++r) {
    for (int c = 0; c < nx; ++c) s.Hxx(r, c) = H(s.x[r], s.x[c]);
    for (int c = 0; c < na; ++c) s.Hxn(r, c) = H(s.x[r], amb[c]);
  }
  for (int r = 0; r < na; ++r) {
    for (int c = 0; c < na; ++c) s.Hnn(r, c) = H(amb[r], amb[c]);
  }
  return s;
}

}  // namespace

Result<Eigen::MatrixXd> AmbiguityCovariance(const Eigen::MatrixXd& H, const std::vector<int>& amb) {
  Result<Split> s = SplitInformation(H, amb);
  if (!s) return s.error();
  Eigen::MatrixXd S = s->Hnn;
  if (!s->x.empty()) {
    Eigen::LDLT<Eigen::MatrixXd> ldlt(s->Hxx);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
        ldlt.vectorD().minCoeff() <= 1e-12 * std::max(1.0, ldlt.vectorD().maxCoeff())) {
      return Failure("the non-ambiguity block of the information matrix is singular");
    }
    S -= s->Hxn.transpose() * ldlt.solve(s->Hxn);
  }
  Eigen::LLT<Eigen::MatrixXd> llt(S);
  if (llt.info() != Eigen::Success) return Failure("the ambiguity Schur complement is singular");
  Eigen::MatrixXd Q = llt.solve(Eigen::MatrixXd::Identity(S.rows(), S.cols()));
  return Eigen::MatrixXd(0.5 * (Q + Q.transpose()));
}

Result<double> AdopOf(const Eigen::MatrixXd& Q) {
  if (Q.rows() == 0) return BadInput("ADOP of an empty covariance");
  Eigen::LLT<Eigen::MatrixXd> llt(Q);
  if (llt.info() != Eigen::Success) return Failure("covariance not positive definite");
  double log_det = 0.0;
  for (int i = 0; i < Q.rows(); ++i) log_det += 2.0 * std::log(llt.matrixL()(i, i));
  return std::exp(log_det / (2.0 * static_cast<double>(Q.rows())));
}

Result<WindowFix> FixWindowAmbiguities(const Eigen::MatrixXd& H, const std::vector<int>& amb,
                                       const Eigen::VectorXd& a_float,
                                       const lambda::LambdaOptions& options, int min_ambiguities) {
  WindowFix out;
  if (a_float.size() != static_cast<int>(amb.size())) {
    return BadInput("a_float and the ambiguity columns differ in size");
  }
  Result<Split> s = SplitInformation(H, amb);
  if (!s) return s.error();
  out.x_columns = s->x;
  out.dx = Eigen::VectorXd::Zero(static_cast<int>(s->x.size()));
  if (static_cast<int>(amb.size()) < min_ambiguities) return out;
  Result<Eigen::MatrixXd> Q = AmbiguityCovariance(H, amb);
  if (!Q) return Q.error();
  out.attempted = true;
  out.Q = *Q;
  Result<double> adop = AdopOf(*Q);
  if (adop) out.adop_cycles = *adop;
  Result<lambda::LambdaResult> lam = lambda::SolveLambda(a_float, *Q, options);
  if (!lam) return lam.error();
  out.ratio = lam->ratio;
  out.success_rate_bootstrap = lam->success_rate_bootstrap;
  out.integers = lam->fixed;
  out.fixed = lam->ratio_passed;
  if (out.fixed && !s->x.empty()) {
    const Eigen::VectorXd db = lam->fixed.cast<double>() - a_float;
    out.dx = -Eigen::LDLT<Eigen::MatrixXd>(s->Hxx).solve(s->Hxn * db);
  }
  return out;
}

std::vector<int> PartialFixSubset(const Eigen::MatrixXd& Q, const Eigen::VectorXd& a_float,
                                  const lambda::LambdaOptions& options, double max_adop_cycles,
                                  double min_success_rate, int min_ambiguities) {
  const int n = static_cast<int>(a_float.size());
  if (Q.rows() != n || Q.cols() != n) return {};
  // Largest variance first; ties by index (determinism).
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return Q(i, i) > Q(j, j); });
  for (int dropped = 1; n - dropped >= std::max(min_ambiguities, 1); ++dropped) {
    std::vector<int> keep(order.begin() + dropped, order.end());
    std::sort(keep.begin(), keep.end());
    const int m = static_cast<int>(keep.size());
    Eigen::MatrixXd Qs(m, m);
    Eigen::VectorXd as(m);
    for (int r = 0; r < m; ++r) {
      as(r) = a_float(keep[r]);
      for (int c = 0; c < m; ++c) Qs(r, c) = Q(keep[r], keep[c]);
    }
    Result<double> adop = AdopOf(Qs);
    if (!adop || *adop > max_adop_cycles) continue;
    Result<lambda::LambdaResult> lam = lambda::SolveLambda(as, Qs, options);
    if (lam && lam->ratio_passed && lam->success_rate_bootstrap >= min_success_rate) return keep;
  }
  return {};
}

}  // namespace canyon::tdla
