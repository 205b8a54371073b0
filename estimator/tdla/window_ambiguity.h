// Float ambiguities of the optimised window, their covariance, LAMBDA and the fixed solution
// (the paper's eqs. 24-29; docs/tdla.md).
//
// With H = J^T W J the information matrix of the window (tangent space; eq. 24), split into
// the ambiguity block n and the rest x, the ambiguity covariance is the inverse of the Schur
// complement (eq. 28's Q_nn):
//   Q_nn = (H_nn - H_nx H_xx^-1 H_xn)^-1,
// equal to the n-block of H^-1. LAMBDA (estimator/lambda/) gives the integers b and the
// ratio; when the ratio test passes, the other states are conditioned on b (the minimiser of
// the quadratic model with n = b):
//   dx = -H_xx^-1 H_xn (b - a_float).
// ADOP = det(Q_nn)^(1/(2m)) (eq. 29); with and without the VS factors by forming H from all
// residual blocks or from all but the VS ones.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.h"
#include "estimator/lambda/ambiguity_types.h"
#include "estimator/lambda/lambda.h"

namespace canyon::tdla {

// Q_nn for the columns `amb` of H (symmetric, the x block positive definite). Errors when a
// block is singular or an index is out of range.
Result<Eigen::MatrixXd> AmbiguityCovariance(const Eigen::MatrixXd& H, const std::vector<int>& amb);

// det(Q)^(1/(2m)) in cycles, through the Cholesky factor (log domain). Error when Q is not
// positive definite.
Result<double> AdopOf(const Eigen::MatrixXd& Q);

struct WindowFix {
  bool attempted = false;
  bool fixed = false;
  double ratio = 0.0;
  double adop_cycles = 0.0;
  double success_rate_bootstrap = 0.0;
  lambda::IntVector integers;  // per ambiguity column, in the order of `amb`
  Eigen::VectorXd dx;          // correction of the non-ambiguity columns (ascending index)
  std::vector<int> x_columns;  // those columns
  Eigen::MatrixXd Q;           // Q_nn of the ambiguity columns (when attempted)
};

// LAMBDA on a_float (the current values of the ambiguity columns) with Q_nn from H.
Result<WindowFix> FixWindowAmbiguities(const Eigen::MatrixXd& H, const std::vector<int>& amb,
                                       const Eigen::VectorXd& a_float,
                                       const lambda::LambdaOptions& options, int min_ambiguities = 2);

// Partial fixing in the original ambiguities (our addition, docs/tdla.md "Partial fixing"):
// when the whole set fails, the ambiguity with the largest marginal variance leaves, one at a
// time, until LAMBDA on the rest (a subset's covariance is its block of Q) passes the ratio
// test with an ADOP of at most max_adop_cycles and a bootstrapped success rate of at least
// min_success_rate, keeping min_ambiguities at least. Returns the kept indices into a_float
// (ascending), empty when no subset passes. Teunissen, Joosten & Tiberius (1999) fix by
// success rate in the decorrelated order instead; in the original order a subset is whole
// satellite pairs, which fix and hold can carry on.
std::vector<int> PartialFixSubset(const Eigen::MatrixXd& Q, const Eigen::VectorXd& a_float,
                                  const lambda::LambdaOptions& options, double max_adop_cycles,
                                  double min_success_rate, int min_ambiguities);

}  // namespace canyon::tdla
