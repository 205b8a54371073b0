// Global pose graph: a drifted LIO chain is pulled back to the GNSS positions.
#include <cmath>

#include <gtest/gtest.h>

#include "estimator/tdla/pose_graph.h"

namespace canyon::tdla {
namespace {

MapPose TruthAt(int k) {
  // 1 m steps along a gentle curve (yaw grows 0.01 rad per keyframe).
  MapPose p;
  double x = 0, y = 0, yaw = 0;
  for (int i = 0; i < k; ++i) {
    x += std::cos(yaw);
    y += std::sin(yaw);
    yaw += 0.01;
  }
  p.p_enu_m = Eigen::Vector3d(x, y, 0.1 * std::sin(0.05 * k));
  p.q_enu_body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

// rotation_sigma: the weak attitude prior toward the LIO (0 = off). The LIO's yaw here drifts
// to 0.24 rad; the prior holds the graph's yaw partway toward it.
void DriftedChainPulledBackToGnss(double rotation_sigma, double yaw_tolerance) {
  const Eigen::Vector3d lever(0.2, 0.0, 1.0);
  PoseGraphOptions o;
  o.abs_rotation_sigma_rad = rotation_sigma;
  GlobalPoseGraph graph(o, lever);
  // LIO: each relative step has 1 % too much length and 2 mrad too much yaw.
  MapPose lio = TruthAt(0);
  const int n = 120;
  double drift_before = 0.0;
  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      const MapPose a = TruthAt(k - 1), b = TruthAt(k);
      const Eigen::Vector3d t_rel = a.q_enu_body.conjugate() * (b.p_enu_m - a.p_enu_m) * 1.01;
      const Eigen::Quaterniond q_rel =
          a.q_enu_body.conjugate() * b.q_enu_body *
          Eigen::Quaterniond(Eigen::AngleAxisd(0.002, Eigen::Vector3d::UnitZ()));
      lio.p_enu_m += lio.q_enu_body * t_rel;
      lio.q_enu_body = (lio.q_enu_body * q_rel).normalized();
    }
    graph.AddKeyframe(k, lio);
    drift_before = std::max(drift_before, (lio.p_enu_m - TruthAt(k).p_enu_m).norm());
    if (k % 10 == 0 || k == n - 1) {
      const MapPose t = TruthAt(k);
      ASSERT_TRUE(graph.AddGnssPrior(k, t.p_enu_m + t.q_enu_body * lever,
                                     Eigen::Vector3d::Constant(0.02)));
    }
  }
  EXPECT_GT(drift_before, 10.0);
  ASSERT_TRUE(graph.Optimize().ok());
  double worst = 0.0, worst_yaw = 0.0;
  for (const auto& [k, p] : graph.poses()) {
    const MapPose t = TruthAt(static_cast<int>(k));
    worst = std::max(worst, (p.p_enu_m - t.p_enu_m).norm());
    worst_yaw = std::max(worst_yaw, t.q_enu_body.angularDistance(p.q_enu_body));
  }
  EXPECT_LT(worst, 0.3);
  EXPECT_LT(worst_yaw, yaw_tolerance);
  EXPECT_FALSE(graph.AddGnssPrior(999, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()));
}

TEST(GlobalPoseGraph, DriftedChainPulledBackToGnss) {
  DriftedChainPulledBackToGnss(0.0, 0.03);
  // Default attitude prior: positions as good (measured 4 cm), yaw 0.056 rad (LIO: 0.24).
  DriftedChainPulledBackToGnss(PoseGraphOptions{}.abs_rotation_sigma_rad, 0.08);
}

TEST(GlobalPoseGraph, ClusteredPriorsDoNotRotateTheChain) {
  // The LIO chain is right; two priors 1 m apart at its start disagree by 5 cm sideways (code
  // noise). Position priors alone would turn the whole chain by ~0.05 rad about them, 2.5 m
  // at its end; the weak rotation prior toward the LIO attitude keeps the end within 0.3 m.
  const int n = 50;
  for (double sigma : {0.0, PoseGraphOptions{}.abs_rotation_sigma_rad}) {
    PoseGraphOptions o;
    o.abs_rotation_sigma_rad = sigma;
    GlobalPoseGraph graph(o, Eigen::Vector3d::Zero());
    for (int k = 0; k < n; ++k) {
      MapPose p;
      p.p_enu_m = Eigen::Vector3d(k, 0, 0);
      p.q_enu_body = Eigen::Quaterniond::Identity();
      graph.AddKeyframe(k, p);
    }
    ASSERT_TRUE(graph.AddGnssPrior(0, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::Constant(0.02)));
    ASSERT_TRUE(graph.AddGnssPrior(1, Eigen::Vector3d(1, 0.05, 0), Eigen::Vector3d::Constant(0.02)));
    ASSERT_TRUE(graph.Optimize().ok());
    const double lateral_end = std::abs(graph.poses().at(n - 1).p_enu_m.y());
    if (sigma == 0.0) {
      EXPECT_GT(lateral_end, 1.0);
    } else {
      EXPECT_LT(lateral_end, 0.3);
    }
  }
}

TEST(GlobalPoseGraph, WithoutPriorsKeepsTheLioChain) {
  GlobalPoseGraph graph(PoseGraphOptions{}, Eigen::Vector3d::Zero());
  for (int k = 0; k < 20; ++k) graph.AddKeyframe(k, TruthAt(k));
  ASSERT_TRUE(graph.Optimize().ok());
  for (const auto& [k, p] : graph.poses()) {
    EXPECT_LT((p.p_enu_m - TruthAt(static_cast<int>(k)).p_enu_m).norm(), 1e-6);
  }
}

TEST(GlobalPoseGraph, NewKeyframesInheritTheCorrection) {
  // After a correction of +5 m east, a new LIO keyframe starts 5 m east of its LIO pose.
  GlobalPoseGraph graph(PoseGraphOptions{}, Eigen::Vector3d::Zero());
  graph.AddKeyframe(0, TruthAt(0));
  graph.AddKeyframe(1, TruthAt(1));
  ASSERT_TRUE(graph.AddGnssPrior(0, TruthAt(0).p_enu_m + Eigen::Vector3d(5, 0, 0),
                                 Eigen::Vector3d::Constant(0.01)));
  ASSERT_TRUE(graph.AddGnssPrior(1, TruthAt(1).p_enu_m + Eigen::Vector3d(5, 0, 0),
                                 Eigen::Vector3d::Constant(0.01)));
  ASSERT_TRUE(graph.Optimize().ok());
  graph.AddKeyframe(2, TruthAt(2));
  EXPECT_NEAR((graph.poses().at(2).p_enu_m - TruthAt(2).p_enu_m).x(), 5.0, 0.01);
}

}  // namespace
}  // namespace canyon::tdla
