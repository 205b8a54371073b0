// NLOS detection on the sliding-window point-cloud map against a synthetic wall: a satellite
// behind it is flagged, one above it or on the open side is not; the map follows corrected
// keyframe poses and keeps only the last n keyframes.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "estimator/tdla/nlos_map.h"

namespace canyon::tdla {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A wall in the plane x = 10 m (ENU east), y in [-50, 50], height 0..20 m, 0.2 m point spacing.
std::vector<Eigen::Vector3d> Wall() {
  std::vector<Eigen::Vector3d> p;
  for (double y = -50; y <= 50; y += 0.2) {
    for (double z = 0; z <= 20; z += 0.2) p.emplace_back(10.0, y, z);
  }
  return p;
}

TEST(NlosMap, SatelliteBehindTheWallIsBlockedOneAboveIsNot) {
  NlosMap map(NlosMapOptions{});
  map.AddKeyframe(0, MapPose{}, Wall());
  const Eigen::Vector3d ant(0, 0, 1.5);
  // East at 30 deg: the ray meets x = 10 at 1.5 + 10 tan 30 = 7.3 m < 20 m.
  EXPECT_TRUE(map.IsBlocked(ant, NlosMap::LosFromAzEl(90 * kDeg, 30 * kDeg)));
  // East at 70 deg: at x = 10 the ray is 29 m high, above the wall.
  EXPECT_FALSE(map.IsBlocked(ant, NlosMap::LosFromAzEl(90 * kDeg, 70 * kDeg)));
  // West at 20 deg: open side.
  EXPECT_FALSE(map.IsBlocked(ant, NlosMap::LosFromAzEl(270 * kDeg, 20 * kDeg)));
  // The wall's top edge: atan((20 - 1.5) / 10) = 61.6 deg; 58 deg blocked, 65 deg clear.
  EXPECT_TRUE(map.IsBlocked(ant, NlosMap::LosFromAzEl(90 * kDeg, 58 * kDeg)));
  EXPECT_FALSE(map.IsBlocked(ant, NlosMap::LosFromAzEl(90 * kDeg, 65 * kDeg)));
  // North-east at 30 deg: the ray meets x = 10 at y = 10, inside the wall's extent.
  EXPECT_TRUE(map.IsBlocked(ant, NlosMap::LosFromAzEl(45 * kDeg, 30 * kDeg)));
}

// A map of one wall at x = 10 m seen only up to top_m (the LiDAR's upper field of view), its
// highest row of points from the top ring when top_ring.
std::unique_ptr<NlosMap> CutWallMap(double top_m, bool top_ring, const NlosMapOptions& o = {}) {
  std::vector<Eigen::Vector3d> p;
  std::vector<bool> t;
  for (double y = -50; y <= 50; y += 0.2) {
    for (double z = 0; z <= top_m + 1e-9; z += 0.2) {
      p.emplace_back(10.0, y, z);
      t.push_back(top_ring && z > top_m - 0.1);
    }
  }
  auto map = std::make_unique<NlosMap>(o);
  map->AddKeyframe(0, MapPose{}, p, t);
  return map;
}

TEST(NlosMap, WallCutByTheFieldOfViewContinuesUpwards) {
  const Eigen::Vector3d ant(0, 0, 1.5);
  const Eigen::Vector3d east60 = NlosMap::LosFromAzEl(90 * kDeg, 60 * kDeg);
  const auto open = CutWallMap(3.0, true);
  // At x = 10 the ray is 1.5 + 10 tan 60 = 18.8 m high, far above the 3 m seen: the wall's top
  // was cut by the field of view, so it is taken to continue and the satellite is blocked.
  EXPECT_TRUE(open->IsBlocked(ant, east60));
  EXPECT_FALSE(open->IsBlocked(ant, NlosMap::LosFromAzEl(270 * kDeg, 60 * kDeg)));  // open side
  // North-east at 60 deg crosses x = 10 at y = 10, inside the wall's extent; at azimuth 9 deg
  // it crosses x = 10 at y = 63 m, beyond the wall's end at y = 50.
  EXPECT_TRUE(open->IsBlocked(ant, NlosMap::LosFromAzEl(45 * kDeg, 60 * kDeg)));
  EXPECT_FALSE(open->IsBlocked(ant, NlosMap::LosFromAzEl(9.0 * kDeg, 60 * kDeg)));
  // The same points with their top seen by a lower beam (a roof edge, sky above): clear.
  const auto closed = CutWallMap(3.0, false);
  EXPECT_FALSE(closed->IsBlocked(ant, east60));
  // Below its top the closed wall still blocks (the paper's neighbour search).
  EXPECT_TRUE(closed->IsBlocked(ant, NlosMap::LosFromAzEl(90 * kDeg, 5 * kDeg)));
  // The option off: the paper's search only.
  NlosMapOptions off;
  off.open_top_columns = false;
  EXPECT_FALSE(CutWallMap(3.0, true, off)->IsBlocked(ant, east60));
  // An open-topped obstacle whose top is less than wall_min_height_m (1 m) above the antenna
  // (a car roof cut by the beam) is not extended upwards.
  EXPECT_FALSE(CutWallMap(2.2, true)->IsBlocked(ant, east60));
}

TEST(NlosMap, MapFollowsCorrectedPoses) {
  NlosMap map(NlosMapOptions{});
  // The LIO's pose drifted by 90 deg of yaw: its map puts the wall in the north.
  MapPose drifted;
  drifted.q_enu_body = Eigen::Quaterniond(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitZ()));
  map.AddKeyframe(0, drifted, Wall());
  const Eigen::Vector3d ant(0, 0, 1.5);
  const Eigen::Vector3d east30 = NlosMap::LosFromAzEl(90 * kDeg, 30 * kDeg);
  const Eigen::Vector3d north30 = NlosMap::LosFromAzEl(0 * kDeg, 30 * kDeg);
  EXPECT_FALSE(map.IsBlocked(ant, east30));
  EXPECT_TRUE(map.IsBlocked(ant, north30));
  map.UpdatePoses({{0, MapPose{}}});  // the pose graph's correction
  EXPECT_TRUE(map.IsBlocked(ant, east30));
  EXPECT_FALSE(map.IsBlocked(ant, north30));
}

TEST(NlosMap, SlidingWindowDropsOldKeyframes) {
  NlosMapOptions o;
  o.window_keyframes = 3;
  NlosMap map(o);
  map.AddKeyframe(0, MapPose{}, Wall());
  for (int k = 1; k <= 3; ++k) {
    map.AddKeyframe(k, MapPose{}, {Eigen::Vector3d(-100.0 - k, 0, 0)});
  }
  EXPECT_EQ(map.NumKeyframes(), 3u);
  EXPECT_EQ(map.NumPoints(), 3u);
  EXPECT_FALSE(map.IsBlocked(Eigen::Vector3d(0, 0, 1.5), NlosMap::LosFromAzEl(90 * kDeg, 30 * kDeg)));
}

TEST(NlosMap, SparsePointsAndEmptyMapDoNotBlock) {
  NlosMap empty(NlosMapOptions{});
  EXPECT_FALSE(empty.IsBlocked(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  // Two isolated points (below min_neighbours = 3) on the ray: not a wall.
  NlosMap sparse(NlosMapOptions{});
  sparse.AddKeyframe(0, MapPose{}, {Eigen::Vector3d(10, 0, 1.5), Eigen::Vector3d(10.1, 0, 1.5)});
  EXPECT_FALSE(sparse.IsBlocked(Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d::UnitX()));
}

TEST(NlosMap, NearestPlaneOfAWallFollowsTheCorrectedPose) {
  NlosMapOptions o;
  o.voxel_size_m = 0.0;
  NlosMap map(o);
  map.AddKeyframe(0, MapPose{}, Wall());
  Eigen::Vector3d p_a, n;
  // 0.3 m in front of the wall: the plane x = 10, the centroid of the 5 neighbours on it.
  ASSERT_TRUE(map.NearestPlane(Eigen::Vector3d(9.7, 3.05, 4.0), 5, 1.0, 0.1, &p_a, &n));
  EXPECT_NEAR(std::abs(n.x()), 1.0, 1e-9);
  EXPECT_NEAR(p_a.x(), 10.0, 1e-9);
  EXPECT_NEAR(p_a.y(), 3.05, 0.2);
  EXPECT_NEAR(p_a.z(), 4.0, 0.2);
  // 2 m away: no neighbours within 1 m.
  EXPECT_FALSE(map.NearestPlane(Eigen::Vector3d(8.0, 3.0, 4.0), 5, 1.0, 0.1, &p_a, &n));
  // The keyframe's pose corrected 0.5 m east: the plane moves with it.
  MapPose moved;
  moved.p_enu_m = Eigen::Vector3d(0.5, 0, 0);
  map.UpdatePoses({{0, moved}});
  ASSERT_TRUE(map.NearestPlane(Eigen::Vector3d(9.9, 3.05, 4.0), 5, 1.0, 0.1, &p_a, &n));
  EXPECT_NEAR(p_a.x(), 10.5, 1e-9);
}

TEST(NlosMap, NearestPlaneRejectsCornersLinesAndEmptyMaps) {
  Eigen::Vector3d p_a, n;
  NlosMap empty(NlosMapOptions{});
  EXPECT_FALSE(empty.NearestPlane(Eigen::Vector3d::Zero(), 5, 1.0, 0.1, &p_a, &n));
  NlosMapOptions o;
  o.voxel_size_m = 0.0;
  // Points on a line (a pole): no plane.
  std::vector<Eigen::Vector3d> pole;
  for (double z = 0; z <= 5; z += 0.1) pole.emplace_back(2, 2, z);
  NlosMap line(o);
  line.AddKeyframe(0, MapPose{}, pole);
  EXPECT_FALSE(line.NearestPlane(Eigen::Vector3d(2.05, 2, 1.0), 5, 1.0, 0.1, &p_a, &n));
  // The edge of a box: neighbours on two perpendicular faces are not one plane (deviation up
  // to ~0.2 m), but accepted with a 0.5 m tolerance.
  std::vector<Eigen::Vector3d> edge;
  for (double t = 0; t <= 0.6; t += 0.2) {
    for (double z = 0; z <= 2; z += 0.2) {
      edge.emplace_back(t, 0, z);
      if (t > 0) edge.emplace_back(0, t, z);
    }
  }
  NlosMap corner(o);
  corner.AddKeyframe(0, MapPose{}, edge);
  EXPECT_FALSE(corner.NearestPlane(Eigen::Vector3d(0.1, 0.1, 1.0), 12, 1.0, 0.05, &p_a, &n));
  EXPECT_TRUE(corner.NearestPlane(Eigen::Vector3d(0.1, 0.1, 1.0), 12, 1.0, 0.5, &p_a, &n));
}

// The map's grid against brute force over every point: random planar patches and scattered
// points under a rotated, shifted keyframe pose; lines of sight at random directions (the
// map-point test alone: open-topped columns off) and nearest planes at radii below, at and above
// the search radius (the grid's first ring and its widened search).
TEST(NlosMap, GridAgreesWithBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> body;
  for (int patch = 0; patch < 40; ++patch) {
    const Eigen::Vector3d c(15 * u(rng), 15 * u(rng), 5 + 5 * u(rng));
    const Eigen::Vector3d a = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d b = a.cross(Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
    for (int i = 0; i < 150; ++i) body.push_back(c + 2.0 * u(rng) * a + 2.0 * u(rng) * b);
  }
  for (int i = 0; i < 1500; ++i) body.emplace_back(15 * u(rng), 15 * u(rng), 5 + 5 * u(rng));
  MapPose pose;
  pose.p_enu_m = Eigen::Vector3d(3.2, -1.7, 0.4);
  pose.q_enu_body = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.1, 0.2, 1.0).normalized()));
  std::vector<Eigen::Vector3d> enu;
  double top = -1e300;
  for (const auto& p : body) {
    enu.push_back(pose.q_enu_body.toRotationMatrix() * p + pose.p_enu_m);
    top = std::max(top, enu.back().z());
  }
  const auto count_within = [&](const Eigen::Vector3d& q, double r) {
    int n = 0;
    for (const auto& p : enu) n += (q - p).squaredNorm() <= r * r ? 1 : 0;
    return n;
  };
  int blocked = 0, clear = 0, planes = 0, none = 0;
  for (double radius : {0.3, 0.6, 1.1}) {
    for (int k : {1, 3, 6}) {
      NlosMapOptions o;
      o.voxel_size_m = 0.0;
      o.open_top_columns = false;
      o.radius_m = radius;
      o.min_neighbours = k;
      o.max_distance_m = 40.0;
      NlosMap map(o);
      map.AddKeyframe(0, pose, body);
      for (int ray = 0; ray < 60; ++ray) {
        const Eigen::Vector3d p(10 * u(rng), 10 * u(rng), 1.5 + u(rng));
        const Eigen::Vector3d los = NlosMap::LosFromAzEl(3.14159265358979 * u(rng), 0.75 * (1.0 + u(rng)));
        bool expect = false;
        for (double s = o.start_distance_m; s <= o.max_distance_m && !expect; s += o.step_m) {
          const Eigen::Vector3d q = p + s * los.normalized();
          if (q.z() > top + radius) break;
          expect = count_within(q, radius) >= k;
        }
        EXPECT_EQ(map.IsBlocked(p, los), expect) << "radius " << radius << " k " << k << " ray " << ray;
        (expect ? blocked : clear) += 1;
      }
      for (double max_d : {0.4 * radius, radius, 2.5 * radius}) {
        for (int q_i = 0; q_i < 40; ++q_i) {
          const Eigen::Vector3d q(15 * u(rng), 15 * u(rng), 5 + 5 * u(rng));
          std::vector<std::pair<double, int>> d;
          for (int i = 0; i < static_cast<int>(enu.size()); ++i) d.emplace_back((q - enu[i]).squaredNorm(), i);
          std::sort(d.begin(), d.end());
          const int kn = 5;
          Eigen::Vector3d p_a, n;
          const bool ok = map.NearestPlane(q, kn, max_d, 100.0, &p_a, &n);
          if (d[kn - 1].first > max_d * max_d) {
            EXPECT_FALSE(ok);
            ++none;
            continue;
          }
          Eigen::Vector3d mean = Eigen::Vector3d::Zero();
          for (int i = 0; i < kn; ++i) mean += enu[d[i].second];
          mean /= kn;
          // The five may be collinear only by chance (then no plane); otherwise the same points.
          if (!ok) continue;
          EXPECT_NEAR((p_a - mean).norm(), 0.0, 1e-9);
          ++planes;
        }
      }
    }
  }
  // Both verdicts and both plane outcomes were exercised.
  EXPECT_GT(blocked, 50);
  EXPECT_GT(clear, 50);
  EXPECT_GT(planes, 100);
  EXPECT_GT(none, 50);
}

}  // namespace
}  // namespace canyon::tdla
