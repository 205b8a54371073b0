// PointGrid against brute force over every point: the k nearest within a distance (below, at
// and beyond the grid's radius, so that both its first ring and its widened search answer), the
// count test within the radius, and points exactly at the radius on a lattice of the cell's size.
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "estimator/lidar/point_grid.h"

namespace canyon::lidar {
namespace {

std::vector<std::pair<double, uint32_t>> BruteNearest(const std::vector<Eigen::Vector3d>& pts,
                                                      const Eigen::Vector3d& q, int k, double max_d) {
  std::vector<std::pair<double, uint32_t>> d;
  for (uint32_t i = 0; i < pts.size(); ++i) {
    const double d2 = (q - pts[i]).squaredNorm();
    if (d2 <= max_d * max_d) d.emplace_back(d2, i);
  }
  std::sort(d.begin(), d.end());
  if (d.size() > static_cast<size_t>(k)) d.resize(k);
  return d;
}

TEST(PointGrid, NearestAndCountMatchBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 4000; ++i) pts.emplace_back(300 + 6 * u(rng), -40 + 6 * u(rng), 2 * u(rng));
  int full = 0, partial = 0, empty = 0;
  for (double radius : {0.25, 0.6}) {
    const PointGrid grid(&pts, radius);
    for (double max_d : {0.5 * radius, radius, 2.7 * radius}) {
      for (int k : {1, 5, 40}) {
        for (int n = 0; n < 60; ++n) {
          const Eigen::Vector3d q(300 + 6.5 * u(rng), -40 + 6.5 * u(rng), 2.5 * u(rng));
          const auto expect = BruteNearest(pts, q, k, max_d);
          uint32_t idx[40];
          double d2[40];
          const int found = grid.NearestWithin(q, k, max_d, idx, d2);
          ASSERT_EQ(found, static_cast<int>(expect.size())) << radius << " " << max_d << " " << k;
          for (int i = 0; i < found; ++i) {
            EXPECT_EQ(idx[i], expect[i].second);
            EXPECT_NEAR(d2[i], expect[i].first, 1e-12);
          }
          (found == k ? full : found > 0 ? partial : empty) += 1;
          const auto within = BruteNearest(pts, q, k, radius);
          EXPECT_EQ(grid.AtLeastWithinRadius(q, k), static_cast<int>(within.size()) == k);
        }
      }
    }
  }
  EXPECT_GT(full, 100);
  EXPECT_GT(partial, 50);
  EXPECT_GT(empty, 20);
}

TEST(PointGrid, PointsExactlyAtTheRadiusAreFound) {
  // A lattice of the radius's spacing, queried at lattice points: the six axis neighbours lie
  // exactly one radius away, in the neighbouring cells.
  const double r = 0.6;
  std::vector<Eigen::Vector3d> pts;
  for (int i = -3; i <= 3; ++i) {
    for (int j = -3; j <= 3; ++j) {
      for (int k = -3; k <= 3; ++k) pts.emplace_back(i * r, j * r, k * r);
    }
  }
  const PointGrid grid(&pts, r);
  uint32_t idx[7];
  double d2[7];
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(r, -2 * r, r)}) {
    EXPECT_EQ(grid.NearestWithin(q, 7, r, idx, d2), 7);
    EXPECT_TRUE(grid.AtLeastWithinRadius(q, 7));
    EXPECT_FALSE(grid.AtLeastWithinRadius(q, 8));  // the next ones are sqrt(2) r away
  }
  const std::vector<Eigen::Vector3d> none;
  const PointGrid empty(&none, r);
  EXPECT_EQ(empty.NearestWithin(Eigen::Vector3d::Zero(), 3, 1.0, idx, d2), 0);
  EXPECT_FALSE(empty.AtLeastWithinRadius(Eigen::Vector3d::Zero(), 1));
}

}  // namespace
}  // namespace canyon::lidar
