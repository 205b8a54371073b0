// The point-to-plane residual against an independent Eigen computation, and its analytic
// Jacobian against central differences (ambient coordinates) and Ceres' GradientChecker on the
// pose manifold.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>

#include "estimator/lidar/point_to_plane_factor.h"

namespace canyon::lidar {
namespace {

struct Case {
  PointToPlaneObservation obs;
  LidarExtrinsic ext;
  Pose7 pose;
};

Case RandomCase(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Case c;
  c.obs.p_lidar_m = Eigen::Vector3d(10 * g(rng), 10 * g(rng), 2 * g(rng));
  c.obs.p_a_enu_m = Eigen::Vector3d(100 * g(rng), 100 * g(rng), 5 * g(rng));
  c.obs.n_enu = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  c.obs.sigma_m = 0.03 + 0.01 * std::abs(g(rng));
  c.ext.p_lidar_in_body_m = Eigen::Vector3d(0.1 * g(rng), 0.1 * g(rng), 0.28);
  c.ext.R_lidar_to_body = Eigen::AngleAxisd(0.1 * std::abs(g(rng)), Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized())
                              .toRotationMatrix();
  const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
  c.pose = {100 * g(rng), 100 * g(rng), 3 * g(rng), q.x(), q.y(), q.z(), q.w()};
  return c;
}

TEST(PointToPlaneFactor, ResidualMatchesEigenTransform) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 50; ++i) {
    const Case c = RandomCase(rng);
    const Eigen::Vector3d p_enu = PoseToIsometry(c.pose) * c.ext.T_body_lidar() * c.obs.p_lidar_m;
    const double expected = (p_enu - c.obs.p_a_enu_m).dot(c.obs.n_enu) / c.obs.sigma_m;
    EXPECT_NEAR(PointToPlaneResidual(c.obs, c.ext, c.pose.data()), expected, 1e-9 * (1 + std::abs(expected)));
    std::unique_ptr<ceres::CostFunction> cost(CreatePointToPlaneCost(c.obs, c.ext));
    const double* params[1] = {c.pose.data()};
    double r = 0.0;
    ASSERT_TRUE(cost->Evaluate(params, &r, nullptr));
    EXPECT_NEAR(r, expected, 1e-9 * (1 + std::abs(expected)));
  }
}

TEST(PointToPlaneFactor, ExtrinsicMatters) {
  std::mt19937_64 rng(12);
  Case c = RandomCase(rng);
  const double with = PointToPlaneResidual(c.obs, c.ext, c.pose.data());
  c.ext.p_lidar_in_body_m += Eigen::Vector3d(0, 0, 1.0);  // 1 m up in the body frame
  const double moved = PointToPlaneResidual(c.obs, c.ext, c.pose.data());
  const Eigen::Vector3d up_enu = PoseToIsometry(c.pose).rotation() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((moved - with) * c.obs.sigma_m, up_enu.dot(c.obs.n_enu), 1e-9);
}

TEST(PointToPlaneFactor, AnalyticJacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 50; ++i) {
    const Case c = RandomCase(rng);
    double J[7];
    PointToPlaneResidual(c.obs, c.ext, c.pose.data(), J);
    for (int k = 0; k < 7; ++k) {
      const double h = k < 3 ? 1e-4 : 1e-6;
      Pose7 plus = c.pose, minus = c.pose;
      plus[k] += h;
      minus[k] -= h;
      const double num = (PointToPlaneResidual(c.obs, c.ext, plus.data()) -
                          PointToPlaneResidual(c.obs, c.ext, minus.data())) / (2 * h);
      EXPECT_NEAR(J[k], num, 1e-6 * (1.0 + std::abs(num))) << "case " << i << " column " << k;
    }
  }
}

TEST(PointToPlaneFactor, GradientCheckerOnPoseManifold) {
  std::mt19937_64 rng(14);
  ceres::ProductManifold<ceres::EuclideanManifold<3>, ceres::EigenQuaternionManifold> manifold;
  std::vector<const ceres::Manifold*> manifolds = {&manifold};
  for (int i = 0; i < 20; ++i) {
    const Case c = RandomCase(rng);
    std::unique_ptr<ceres::CostFunction> cost(CreatePointToPlaneCost(c.obs, c.ext));
    ceres::NumericDiffOptions nd;
    ceres::GradientChecker checker(cost.get(), &manifolds, nd);
    const double* params[1] = {c.pose.data()};
    // No ProbeResults here: its Eigen matrices are allocated inside libceres and freed by this
    // translation unit, which AddressSanitizer reports as a mismatched aligned free (the
    // sanitizer build); the case index says which probe failed.
    EXPECT_TRUE(checker.Probe(params, 1e-7, nullptr)) << "case " << i;
  }
}

}  // namespace
}  // namespace canyon::lidar
