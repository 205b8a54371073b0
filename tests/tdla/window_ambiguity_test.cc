// Float ambiguity covariance by the Schur complement against the dense inverse, ADOP against
// its closed form, the fixed solution against least squares with the true integers, and the
// information matrix of a Ceres problem against J^T J.
#include <cmath>
#include <random>

#include <ceres/problem.h>
#include <ceres/sized_cost_function.h>
#include <gtest/gtest.h>

#include "estimator/tdla/window_ambiguity.h"
#include "estimator/tdla/window_information.h"

namespace canyon::tdla {
namespace {

Eigen::MatrixXd RandomSpd(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(n + 3, n);
  for (int i = 0; i < A.rows(); ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
  }
  return A.transpose() * A + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

TEST(WindowAmbiguity, SchurComplementEqualsDenseInverseBlock) {
  const Eigen::MatrixXd H = RandomSpd(14, 3);
  const std::vector<int> amb = {2, 5, 6, 11, 13};
  Result<Eigen::MatrixXd> Q = AmbiguityCovariance(H, amb);
  ASSERT_TRUE(Q.ok());
  const Eigen::MatrixXd Hinv = H.inverse();
  for (size_t r = 0; r < amb.size(); ++r) {
    for (size_t c = 0; c < amb.size(); ++c) {
      EXPECT_NEAR((*Q)(r, c), Hinv(amb[r], amb[c]), 1e-10 * std::abs(Hinv(amb[r], amb[r])));
    }
  }
  EXPECT_FALSE(AmbiguityCovariance(H, {2, 2}).ok());
  EXPECT_FALSE(AmbiguityCovariance(H, {20}).ok());
  // A singular non-ambiguity block is an error, not a wrong covariance.
  Eigen::MatrixXd S = H;
  S.row(0).setZero();
  S.col(0).setZero();
  EXPECT_FALSE(AmbiguityCovariance(S, amb).ok());
}

TEST(WindowAmbiguity, AdopClosedForm) {
  Eigen::MatrixXd Q = Eigen::Vector3d(0.04, 0.09, 0.25).asDiagonal();
  // det = 0.04 * 0.09 * 0.25 = 9e-4; ADOP = det^(1/6).
  Result<double> a = AdopOf(Q);
  ASSERT_TRUE(a.ok());
  EXPECT_NEAR(*a, std::pow(9e-4, 1.0 / 6.0), 1e-12);
  // Invariant under a unimodular transform Z^T Q Z.
  Eigen::Matrix3d Z;
  Z << 1, 2, 0, 0, 1, 0, 1, 3, 1;
  EXPECT_NEAR(*AdopOf(Z.transpose() * Q * Z), *a, 1e-12);
  // More information on the rest of the window (a stronger position) lowers the ADOP.
  const Eigen::MatrixXd H = RandomSpd(8, 9);
  Eigen::MatrixXd H2 = H;
  H2.topLeftCorner(3, 3) += 50.0 * Eigen::Matrix3d::Identity();
  const std::vector<int> amb = {4, 5, 6, 7};
  EXPECT_LT(*AdopOf(*AmbiguityCovariance(H2, amb)), *AdopOf(*AmbiguityCovariance(H, amb)));
}

TEST(WindowAmbiguity, FixedSolutionEqualsLeastSquaresWithTrueIntegers) {
  // y = A x + B n + e: 3 position-like states, 4 ambiguities; 12 code-like rows (sigma 1) and
  // 8 carrier-like rows over two "epochs" (sigma 0.01, wavelength-scaled ambiguity columns).
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  const int nx = 3, nn = 4;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(20, nx + nn);
  Eigen::VectorXd y(20);
  const Eigen::Vector3d x_true(1.0, -2.0, 0.5);
  Eigen::VectorXd n_true(nn);
  n_true << 3, -7, 12, 1;
  for (int i = 0; i < 20; ++i) {
    const double sigma = i < 12 ? 1.0 : 0.01;
    for (int j = 0; j < nx; ++j) J(i, j) = g(rng);
    if (i >= 12) J(i, nx + (i - 12) % nn) = 0.19;
    y(i) = J.row(i).dot((Eigen::VectorXd(nx + nn) << x_true, n_true).finished()) +
           sigma * 0.1 * g(rng);
    J.row(i) /= sigma;
    y(i) /= sigma;
  }
  const Eigen::MatrixXd H = J.transpose() * J;
  const Eigen::VectorXd x_float = H.ldlt().solve(J.transpose() * y);
  std::vector<int> amb = {3, 4, 5, 6};
  lambda::LambdaOptions lo;
  Result<WindowFix> fix = FixWindowAmbiguities(H, amb, x_float.tail(nn), lo);
  ASSERT_TRUE(fix.ok());
  ASSERT_TRUE(fix->attempted);
  ASSERT_TRUE(fix->fixed) << "ratio " << fix->ratio;
  for (int i = 0; i < nn; ++i) EXPECT_EQ(fix->integers(i), n_true(i));
  // Least squares for x with n held at the true integers.
  const Eigen::MatrixXd Jx = J.leftCols(nx);
  const Eigen::VectorXd x_fixed =
      (Jx.transpose() * Jx).ldlt().solve(Jx.transpose() * (y - J.rightCols(nn) * n_true));
  ASSERT_EQ(fix->x_columns, (std::vector<int>{0, 1, 2}));
  for (int i = 0; i < nx; ++i) EXPECT_NEAR(x_float(i) + fix->dx(i), x_fixed(i), 1e-9);
  EXPECT_GT(fix->adop_cycles, 0.0);
  // Too few ambiguities: not attempted.
  Result<WindowFix> few = FixWindowAmbiguities(H, {3}, x_float.segment(3, 1), lo, 2);
  ASSERT_TRUE(few.ok());
  EXPECT_FALSE(few->attempted);
}

TEST(WindowAmbiguity, PartialFixDropsTheLargestVariancesUntilTheRatioPasses) {
  // Four well-determined ambiguities (0.05 cycles) near integers and two new chains (1.5
  // cycles) half-way between two: the whole set fails the ratio test, the four pass.
  const int n = 6;
  Eigen::VectorXd sd(n), a(n);
  sd << 0.05, 1.5, 0.05, 0.05, 1.5, 0.05;
  a << 3.02, 7.5, -4.01, 11.03, 0.5, 2.0;
  const Eigen::MatrixXd Q = sd.cwiseAbs2().asDiagonal();
  lambda::LambdaOptions lo;
  Result<lambda::LambdaResult> whole = lambda::SolveLambda(a, Q, lo);
  ASSERT_TRUE(whole.ok());
  EXPECT_FALSE(whole->ratio_passed);
  EXPECT_EQ(PartialFixSubset(Q, a, lo, 0.5, 0.0, 4), (std::vector<int>{0, 2, 3, 5}));
  // Five required: no subset of five passes (one new chain stays in every one).
  EXPECT_TRUE(PartialFixSubset(Q, a, lo, 0.5, 0.0, 5).empty());
  // An ADOP limit below the four's 0.05: nothing.
  EXPECT_TRUE(PartialFixSubset(Q, a, lo, 0.04, 0.0, 4).empty());
  // All weak: nothing.
  EXPECT_TRUE(PartialFixSubset(Eigen::MatrixXd::Identity(n, n) * 2.25, a, lo, 0.5, 0.0, 2).empty());
}

// r = A x (2 residuals, blocks of 2 and 1).
class LinearCost final : public ceres::SizedCostFunction<2, 2, 1> {
 public:
  explicit LinearCost(const Eigen::Matrix<double, 2, 3>& A) : A_(A) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    const Eigen::Vector3d x(p[0][0], p[0][1], p[1][0]);
    Eigen::Map<Eigen::Vector2d> out(r);
    out = A_ * x;
    if (j != nullptr) {
      if (j[0] != nullptr) {
        for (int i = 0; i < 2; ++i) {
          j[0][2 * i] = A_(i, 0);
          j[0][2 * i + 1] = A_(i, 1);
        }
      }
      if (j[1] != nullptr) {
        for (int i = 0; i < 2; ++i) j[1][i] = A_(i, 2);
      }
    }
    return true;
  }

 private:
  Eigen::Matrix<double, 2, 3> A_;
};

TEST(WindowInformation, EqualsJtJ) {
  Eigen::Matrix<double, 2, 3> A1, A2;
  A1 << 1, 2, 3, -1, 0.5, 2;
  A2 << 0, 1, -1, 4, 1, 0;
  double x[2] = {0.1, 0.2}, n[1] = {3.0};
  ceres::Problem problem;
  auto id1 = problem.AddResidualBlock(new LinearCost(A1), nullptr, x, n);
  problem.AddResidualBlock(new LinearCost(A2), nullptr, x, n);
  Eigen::Matrix<double, 4, 3> J;
  J << A1, A2;
  Result<WindowInformation> info = ComputeInformation(&problem, {x, n}, {});
  ASSERT_TRUE(info.ok());
  EXPECT_LT((info->H - J.transpose() * J).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(info->block_offset, (std::vector<int>{0, 2}));
  // Only the first residual block.
  Result<WindowInformation> one = ComputeInformation(&problem, {x, n}, {id1});
  ASSERT_TRUE(one.ok());
  EXPECT_LT((one->H - A1.transpose() * A1).cwiseAbs().maxCoeff(), 1e-12);
  // Reordered blocks: columns follow the requested order.
  Result<WindowInformation> re = ComputeInformation(&problem, {n, x}, {});
  ASSERT_TRUE(re.ok());
  EXPECT_NEAR(re->H(0, 0), (J.transpose() * J)(2, 2), 1e-12);
}

// The blocks in the order residuals first use them, not by address: the block at the higher
// address comes first when its residual was added first, and a block no residual uses is not
// listed.
TEST(WindowInformation, ParameterBlocksInTheOrderResidualsUseThem) {
  Eigen::Matrix<double, 2, 3> A;
  A << 1, 2, 3, -1, 0.5, 2;
  double mem[8] = {0.1, 0.2, 3.0, 0.3, 0.4, 5.0, 7.0, 0.0};
  double* low = mem;       // x of the second residual
  double* high = mem + 3;  // x of the first residual
  double* n1 = mem + 2;
  double* n2 = mem + 5;
  double* unused = mem + 6;
  ceres::Problem problem;
  problem.AddParameterBlock(unused, 1);
  problem.AddResidualBlock(new LinearCost(A), nullptr, high, n2);
  problem.AddResidualBlock(new LinearCost(A), nullptr, low, n1);
  problem.AddResidualBlock(new LinearCost(A), nullptr, low, n2);
  EXPECT_EQ(ParameterBlocksInResidualOrder(&problem), (std::vector<double*>{high, n2, low, n1}));
  std::vector<double*> by_ceres;
  problem.GetParameterBlocks(&by_ceres);
  EXPECT_EQ(by_ceres.size(), 5u);
}

}  // namespace
}  // namespace canyon::tdla
