// Planar features on a synthetic room: every feature lies on a wall, floor or ceiling with the
// right normal, and none sits on an edge or corner of the room, although the sweep has many
// points there.
#include <gtest/gtest.h>

#include <array>
#include <numbers>

#include "estimator/lidar/plane_features.h"
#include "tests/lidar_frontend/synthetic_scans.h"

namespace canyon::lidar {
namespace {

const test::Box kRoom{Eigen::Vector3d(-9, -6, -1.8), Eigen::Vector3d(11, 7, 2.6)};

ScanCloud RoomSweep(double noise_m) {
  test::BoxScene scene;
  scene.room = kRoom;
  test::SweepSpec spec;
  spec.columns = 2170;
  spec.range_noise_m = noise_m;
  spec.seed = 7;
  return test::ScanScene(scene, [](double) { return Eigen::Isometry3d::Identity(); }, spec);
}

// Face index (0..5: -x, +x, -y, +y, -z, +z) and distance of the nearest face.
std::pair<int, double> NearestFace(const Eigen::Vector3d& p) {
  std::array<double, 6> d = {std::abs(p.x() - kRoom.min_m.x()), std::abs(p.x() - kRoom.max_m.x()),
                             std::abs(p.y() - kRoom.min_m.y()), std::abs(p.y() - kRoom.max_m.y()),
                             std::abs(p.z() - kRoom.min_m.z()), std::abs(p.z() - kRoom.max_m.z())};
  int best = 0;
  for (int i = 1; i < 6; ++i) if (d[i] < d[best]) best = i;
  return {best, d[best]};
}

Eigen::Vector3d FaceNormal(int face) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[face / 2] = 1.0;
  return n;
}

TEST(PlaneFeatures, RoomWallsKeptEdgesAndCornersRejected) {
  const ScanCloud cloud = RoomSweep(0.0);
  size_t near_edge_input = 0;
  for (const auto& p : cloud.points) near_edge_input += test::DistanceToBoxEdges(kRoom, p.p_lidar_m) < 0.03;
  ASSERT_GT(near_edge_input, 300u);  // the sweep does see the edges

  const PlanarFeatures f = ExtractPlanarFeatures(cloud, PlaneFeatureOptions{});
  ASSERT_GT(f.points_lidar_m.size(), 1000u);
  EXPECT_GT(f.stats.num_rejected_patch, 0u);
  std::array<int, 6> per_face{}, input_per_face{};
  for (const auto& p : cloud.points) ++input_per_face[NearestFace(p.p_lidar_m).first];
  int bad_normal = 0;
  for (size_t i = 0; i < f.points_lidar_m.size(); ++i) {
    const Eigen::Vector3d& p = f.points_lidar_m[i];
    const auto [face, dist] = NearestFace(p);
    EXPECT_LT(dist, 1e-9);
    EXPECT_GT(test::DistanceToBoxEdges(kRoom, p), 0.03) << p.transpose();
    // The patch normal is the face normal, pointing back to the sensor (inside the room).
    // KNOWN WEAKNESS: patches next to an edge may hold a few points of the other face within
    // max_patch_distance_m and still pass; their normal is then tilted (up to ~20 deg seen).
    bad_normal += std::abs(f.normals_lidar[i].dot(FaceNormal(face))) < std::cos(1.0 * std::numbers::pi / 180.0);
    EXPECT_LT(f.normals_lidar[i].dot(p), 0.0);
    ++per_face[face];
  }
  std::cout << "room: " << f.points_lidar_m.size() << " features, " << bad_normal << " with normal error > 1 deg\n";
  EXPECT_LT(bad_normal, static_cast<int>(f.points_lidar_m.size()) / 20);
  // Every face the sweep sees (the ceiling is above the top beam everywhere in this room) has features.
  for (int face = 0; face < 6; ++face) {
    if (input_per_face[face] > 200) {
      EXPECT_GT(per_face[face], 20) << "face " << face;
    }
  }
}

TEST(PlaneFeatures, NoisyRoomStillOnFaces) {
  const ScanCloud cloud = RoomSweep(0.02);  // the HDL-32E's datasheet sigma
  const PlanarFeatures f = ExtractPlanarFeatures(cloud, PlaneFeatureOptions{});
  ASSERT_GT(f.points_lidar_m.size(), 500u);
  int off_face = 0, bad_normal = 0;
  for (size_t i = 0; i < f.points_lidar_m.size(); ++i) {
    const auto [face, dist] = NearestFace(f.points_lidar_m[i]);
    off_face += dist > 0.08;  // 4 sigma
    bad_normal += std::abs(f.normals_lidar[i].dot(FaceNormal(face))) < std::cos(10.0 * std::numbers::pi / 180.0);
  }
  EXPECT_EQ(off_face, 0);
  std::cout << "noisy room: " << f.points_lidar_m.size() << " features, " << bad_normal << " with normal error > 10 deg\n";
  EXPECT_LT(bad_normal, static_cast<int>(f.points_lidar_m.size()) / 50);
}

TEST(PlaneFeatures, OpenGroundGivesFeatures) {
  // A LiDAR 1.8 m above open flat ground: the downward rings lie 0.2-1.5 m apart on it while
  // 2w+1 columns span a few decimetres, so a patch of fixed windows is three short parallel
  // strokes and failed the spread test for most ground candidates (session 13: the LIO's pitch,
  // hence its height, then rested on the walls and the gyro). The widened windows keep them.
  test::BoxScene scene;
  scene.ground_z_m = -1.8;
  test::SweepSpec spec;
  spec.columns = 2170;
  spec.seed = 3;
  const ScanCloud cloud = test::ScanScene(scene, [](double) { return Eigen::Isometry3d::Identity(); }, spec);
  const PlanarFeatures f = ExtractPlanarFeatures(cloud, PlaneFeatureOptions{});
  ASSERT_GT(f.stats.num_candidates, 200u);
  int vertical = 0;
  for (size_t i = 0; i < f.points_lidar_m.size(); ++i) {
    EXPECT_NEAR(f.points_lidar_m[i].z(), -1.8, 1e-9);
    vertical += f.normals_lidar[i].z() > std::cos(1.0 * std::numbers::pi / 180.0);
  }
  std::cout << "ground: " << f.points_lidar_m.size() << " features of " << f.stats.num_candidates
            << " candidates\n";
  EXPECT_GT(f.points_lidar_m.size(), f.stats.num_candidates * 6 / 10);
  EXPECT_EQ(vertical, static_cast<int>(f.points_lidar_m.size()));
  // The fixed windows of before (at most curvature_half_window columns each side).
  PlaneFeatureOptions fixed;
  fixed.max_patch_half_window = fixed.curvature_half_window;
  const PlanarFeatures g = ExtractPlanarFeatures(cloud, fixed);
  std::cout << "ground, fixed windows: " << g.points_lidar_m.size() << " features\n";
  EXPECT_LT(g.points_lidar_m.size() * 2, f.points_lidar_m.size());
}

TEST(PlaneFeatures, SmoothnessZeroOnALineLargeAtACorner) {
  // One ring: 21 points along a straight wall, then a 90 degree corner.
  ScanCloud cloud;
  cloud.has_ring = true;
  cloud.num_rings = 1;
  for (int i = 0; i < 21; ++i) cloud.points.push_back({Eigen::Vector3d(5.0, -1.0 + 0.1 * i, 0.0), 0.0, 0, 0.f});
  for (int i = 1; i <= 10; ++i) cloud.points.push_back({Eigen::Vector3d(5.0 - 0.1 * i, 1.0, 0.0), 0.0, 0, 0.f});
  PlaneFeatureOptions o;
  const std::vector<double> c = ComputeSmoothness(cloud, o);
  EXPECT_TRUE(std::isnan(c[0]));   // ring end
  EXPECT_LT(c[10], 1e-12);         // middle of the straight part
  EXPECT_GT(c[20], PlaneFeatureOptions{}.max_smoothness);  // the corner: not a candidate
  // Closed form at the corner: sum of the 10 neighbour differences = (-1.5, -1.5, 0) m.
  EXPECT_NEAR(c[20], std::sqrt(2.0) * 1.5 / (10.0 * Eigen::Vector3d(5.0, 1.0, 0.0).norm()), 1e-12);
}

TEST(PlaneFeatures, VoxelDownsampleKeepsOnePerVoxel) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 10; ++i) pts.emplace_back(0.01 * i, 0.0, 0.0);  // one voxel of 0.5 m
  pts.emplace_back(0.7, 0.0, 0.0);
  const std::vector<int> keep = VoxelDownsample(pts, 0.5);
  ASSERT_EQ(keep.size(), 2u);
  EXPECT_TRUE(keep[0] == 4 || keep[0] == 5);  // nearest to the centroid 0.045
  EXPECT_EQ(keep[1], 10);
  PlaneFeatureOptions o;
  o.voxel_size_m = 0.5;
  const PlanarFeatures f = ExtractPlanarFeatures(RoomSweep(0.0), o);
  EXPECT_GT(f.stats.num_rejected_voxel, 0u);
  EXPECT_EQ(f.stats.num_features, f.points_lidar_m.size());
}

TEST(PlaneFeatures, NoRingsNoFeatures) {
  ScanCloud cloud = RoomSweep(0.0);
  cloud.has_ring = false;
  const PlanarFeatures f = ExtractPlanarFeatures(cloud, PlaneFeatureOptions{});
  EXPECT_TRUE(f.points_lidar_m.empty());
  EXPECT_EQ(f.stats.num_input, cloud.points.size());
  PlaneFeatureOptions bad;
  bad.max_plane_ratio = 2.0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("max_plane_ratio"), std::string::npos);
}

}  // namespace
}  // namespace canyon::lidar
