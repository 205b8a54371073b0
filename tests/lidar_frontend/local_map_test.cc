// FindPlane on points sampled from known planes returns the plane's normal (eq. 21) within
// 1e-6 and the exact signed distance; non-planar neighbourhoods (a corner, a ball, a line) are
// rejected; keyframes come and go.
#include <gtest/gtest.h>

#include <random>

#include "estimator/lidar/local_map.h"

namespace canyon::lidar {
namespace {

std::vector<Eigen::Vector3d> SamplePlane(const Eigen::Vector3d& n, const Eigen::Vector3d& origin, double half_m,
                                         double step_m) {
  const Eigen::Vector3d a = n.unitOrthogonal();
  const Eigen::Vector3d b = n.cross(a);
  std::vector<Eigen::Vector3d> pts;
  for (double u = -half_m; u <= half_m + 1e-12; u += step_m) {
    for (double v = -half_m; v <= half_m + 1e-12; v += step_m) pts.push_back(origin + u * a + v * b);
  }
  return pts;
}

TEST(LocalFeatureMap, FindPlaneReturnsKnownNormalAndDistance) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d o(10 * g(rng), 10 * g(rng), 2 * g(rng));
    LocalFeatureMap map;
    map.AddKeyframe(trial, SamplePlane(n, o, 3.0, 0.25));
    // A query 0.2 m off the plane, inside it.
    const Eigen::Vector3d a = n.unitOrthogonal();
    const Eigen::Vector3d q = o + 0.37 * a + 0.2 * n;
    PlaneMatch m;
    ASSERT_TRUE(map.FindPlane(q, &m)) << trial;
    const double angle = std::acos(std::min(1.0, std::abs(m.n_enu.dot(n))));
    EXPECT_LT(angle, 1e-6);
    EXPECT_NEAR(std::abs(m.distance_m), 0.2, 1e-9);
    EXPECT_NEAR(m.n_enu.norm(), 1.0, 1e-12);
    // p_a, p_b, p_c lie on the plane and give n by eq. 21.
    for (const Eigen::Vector3d& p : {m.p_a_enu_m, m.p_b_enu_m, m.p_c_enu_m}) EXPECT_NEAR((p - o).dot(n), 0.0, 1e-9);
    const Eigen::Vector3d c = (m.p_a_enu_m - m.p_b_enu_m).cross(m.p_a_enu_m - m.p_c_enu_m);
    EXPECT_LT((c.normalized() - m.n_enu).norm(), 1e-12);
    EXPECT_NEAR((q - m.p_a_enu_m).dot(m.n_enu), m.distance_m, 1e-12);
  }
}

TEST(LocalFeatureMap, RejectsNonPlanarNeighbourhoods) {
  LocalMapOptions o;
  o.k_neighbours = 8;
  PlaneMatch m;
  // A corner: two perpendicular half-planes meeting along the z axis; query at the edge.
  {
    std::vector<Eigen::Vector3d> pts;
    for (double u = 0.0; u <= 1.0; u += 0.1) {
      for (double z = -0.5; z <= 0.5; z += 0.1) {
        pts.emplace_back(u, 0.0, z);
        pts.emplace_back(0.0, u, z);
      }
    }
    LocalFeatureMap map(o);
    map.AddKeyframe(1, pts);
    EXPECT_FALSE(map.FindPlane(Eigen::Vector3d(0.05, 0.05, 0.0), &m));
    EXPECT_TRUE(map.FindPlane(Eigen::Vector3d(0.8, 0.02, 0.0), &m));  // on one face, far from the edge
    EXPECT_NEAR(std::abs(m.n_enu.y()), 1.0, 1e-9);
  }
  // A ball of random points.
  {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 500; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
    LocalFeatureMap map(o);
    map.AddKeyframe(1, pts);
    int accepted = 0;
    for (int i = 0; i < 50; ++i) accepted += map.FindPlane(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.5, &m);
    EXPECT_EQ(accepted, 0);
  }
  // Collinear points (a single scan line).
  {
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 50; ++i) pts.emplace_back(0.05 * i, 0.0, 0.0);
    LocalFeatureMap map(o);
    map.AddKeyframe(1, pts);
    EXPECT_FALSE(map.FindPlane(Eigen::Vector3d(1.0, 0.1, 0.0), &m));
  }
  // Too far from every map point.
  {
    LocalFeatureMap map(o);
    map.AddKeyframe(1, SamplePlane(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 1.0, 0.1));
    EXPECT_FALSE(map.FindPlane(Eigen::Vector3d(0, 0, 5.0), &m));
    EXPECT_TRUE(map.FindPlane(Eigen::Vector3d(0, 0, 0.3), &m));
  }
}

TEST(LocalFeatureMap, AddRemoveKeyframes) {
  LocalFeatureMap map;
  PlaneMatch m;
  EXPECT_FALSE(map.FindPlane(Eigen::Vector3d::Zero(), &m));  // empty map
  const auto a = SamplePlane(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 2.0, 0.2);
  const auto b = SamplePlane(Eigen::Vector3d::UnitX(), Eigen::Vector3d(50, 0, 0), 2.0, 0.2);
  map.AddKeyframe(10, a);
  map.AddKeyframe(11, b);
  EXPECT_EQ(map.NumKeyframes(), 2u);
  EXPECT_EQ(map.NumPoints(), a.size() + b.size());
  EXPECT_TRUE(map.FindPlane(Eigen::Vector3d(0.1, 0.1, 0.1), &m));
  EXPECT_TRUE(map.FindPlane(Eigen::Vector3d(50.1, 0.1, 0.1), &m));
  EXPECT_NEAR(std::abs(m.n_enu.x()), 1.0, 1e-9);
  EXPECT_TRUE(map.RemoveKeyframe(10));
  EXPECT_FALSE(map.RemoveKeyframe(10));
  EXPECT_EQ(map.KeyframeIds(), std::vector<int64_t>{11});
  EXPECT_FALSE(map.FindPlane(Eigen::Vector3d(0.1, 0.1, 0.1), &m));
  EXPECT_TRUE(map.FindPlane(Eigen::Vector3d(50.1, 0.1, 0.1), &m));
  // Moving the map keeps its tree valid.
  LocalFeatureMap moved = std::move(map);
  EXPECT_TRUE(moved.FindPlane(Eigen::Vector3d(50.1, 0.1, 0.1), &m));
  // Replacing a keyframe under the same id.
  moved.AddKeyframe(11, a);
  EXPECT_EQ(moved.NumPoints(), a.size());
  EXPECT_TRUE(moved.FindPlane(Eigen::Vector3d(0.1, 0.1, 0.1), &m));
  // Non-finite points are dropped, not stored.
  moved.AddKeyframe(12, {Eigen::Vector3d(NAN, 0, 0)});
  EXPECT_EQ(moved.NumPoints(), a.size());
  moved.Clear();
  EXPECT_EQ(moved.NumPoints(), 0u);
}

// Update (add the newest, drop the oldest, one rebuild) leaves the same map as AddKeyframe then
// RemoveKeyframe: same ids, points and plane matches.
TEST(LocalFeatureMap, UpdateEqualsAddThenRemove) {
  const auto a = SamplePlane(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 2.0, 0.2);
  const auto b = SamplePlane(Eigen::Vector3d::UnitX(), Eigen::Vector3d(50, 0, 0), 2.0, 0.2);
  const auto c = SamplePlane(Eigen::Vector3d(0, 1, 1).normalized(), Eigen::Vector3d(0, 30, 0), 2.0, 0.2);
  LocalFeatureMap one, two;
  for (LocalFeatureMap* m : {&one, &two}) {
    m->AddKeyframe(1, a);
    m->AddKeyframe(2, b);
  }
  one.AddKeyframe(3, c);
  one.RemoveKeyframe(1);
  two.Update(3, c, {1, 99});  // an absent id is ignored
  EXPECT_EQ(one.KeyframeIds(), two.KeyframeIds());
  EXPECT_EQ(two.KeyframeIds(), (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(one.NumPoints(), two.NumPoints());
  EXPECT_EQ(two.NumPoints(), b.size() + c.size());
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.1, 0.1, 0.1), Eigen::Vector3d(50.1, 0.3, -0.2),
                                   Eigen::Vector3d(0.2, 30.1, 0.05)}) {
    PlaneMatch m1, m2;
    const bool f1 = one.FindPlane(q, &m1), f2 = two.FindPlane(q, &m2);
    EXPECT_EQ(f1, f2);
    if (f1 && f2) {
      EXPECT_EQ(m1.n_enu, m2.n_enu);
      EXPECT_EQ(m1.distance_m, m2.distance_m);
    }
  }
  PlaneMatch m;
  EXPECT_FALSE(two.FindPlane(Eigen::Vector3d(0.1, 0.1, 0.1), &m));  // keyframe 1 is gone
  EXPECT_TRUE(two.FindPlane(Eigen::Vector3d(0.2, 30.1, 0.05), &m));
  EXPECT_NEAR(std::abs(m.n_enu.dot(Eigen::Vector3d(0, 1, 1).normalized())), 1.0, 1e-6);
}

}  // namespace
}  // namespace canyon::lidar
