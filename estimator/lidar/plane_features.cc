#include "estimator/lidar/plane_features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <tuple>
#include <utility>

#include <Eigen/Eigenvalues>

#include "estimator/lidar/point_kdtree.h"

namespace canyon::lidar {

bool PlaneFeatureOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (curvature_half_window < 1) return fail("curvature_half_window must be >= 1");
  if (!(max_smoothness > 0.0)) return fail("max_smoothness must be > 0");
  if (sectors_per_ring < 1) return fail("sectors_per_ring must be >= 1");
  if (max_per_sector < 1) return fail("max_per_sector must be >= 1");
  if (!(min_range_m >= 0.0 && max_range_m > min_range_m)) return fail("need 0 <= min_range_m < max_range_m");
  if (!(max_neighbour_gap_ratio > 0.0)) return fail("max_neighbour_gap_ratio must be > 0");
  if (!(patch_radius_m > 0.0)) return fail("patch_radius_m must be > 0");
  if (max_patch_half_window < curvature_half_window) {
    return fail("max_patch_half_window must be >= curvature_half_window");
  }
  if (!(max_patch_distance_m > 0.0)) return fail("max_patch_distance_m must be > 0");
  if (!(max_plane_ratio > 0.0 && max_plane_ratio < 1.0)) return fail("max_plane_ratio must be in (0, 1)");
  if (!(min_spread_ratio >= 0.0 && min_spread_ratio < 1.0)) return fail("min_spread_ratio must be in [0, 1)");
  if (!(voxel_size_m >= 0.0)) return fail("voxel_size_m must be >= 0");
  return true;
}

namespace {

// Per ring: |p_k| and |p_{k+1} - p_k| once (each point's window reuses them 2w+1 times).
struct RingNorms {
  std::vector<double> range_m, step_m;
};

RingNorms NormsOf(const ScanCloud& cloud, const std::vector<int>& ring) {
  RingNorms n;
  const size_t m = ring.size();
  n.range_m.resize(m);
  n.step_m.assign(m, 0.0);
  for (size_t k = 0; k < m; ++k) {
    const Eigen::Vector3d& p = cloud.points[ring[k]].p_lidar_m;
    n.range_m[k] = p.norm();
    if (k + 1 < m) n.step_m[k] = (cloud.points[ring[k + 1]].p_lidar_m - p).norm();
  }
  return n;
}

// Smoothness of the point at position k of `ring` (indices into cloud.points); NaN when the
// window leaves the ring or crosses a gap / range jump.
double SmoothnessAt(const ScanCloud& cloud, const std::vector<int>& ring, const RingNorms& norms,
                    int k, const PlaneFeatureOptions& o) {
  const int w = o.curvature_half_window;
  const int m = static_cast<int>(ring.size());
  if (k < w || k + w >= m) return NAN;
  const Eigen::Vector3d& pi = cloud.points[ring[k]].p_lidar_m;
  const double ri = norms.range_m[k];
  if (!(ri > 0.0)) return NAN;
  const double max_gap = o.max_neighbour_gap_ratio * ri;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int j = k - w; j <= k + w; ++j) {
    if (j < k + w && norms.step_m[j] > max_gap) return NAN;
    if (std::abs(norms.range_m[j] - ri) > max_gap) return NAN;
    sum += cloud.points[ring[j]].p_lidar_m - pi;
  }
  return sum.norm() / (2.0 * w * ri);  // LOAM eq. (1)
}

struct RingTree {
  std::vector<Eigen::Vector3d> points;
  std::unique_ptr<PointKdTree> tree;
};

struct PatchPlane {
  Eigen::Vector3d centroid;
  Eigen::Vector3d normal;
  Eigen::Vector3d eigenvalues;  // ascending
  double max_distance;
};

PatchPlane FitPatch(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - c) * (p - c).transpose();
  cov /= static_cast<double>(pts.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  PatchPlane out;
  out.centroid = c;
  out.normal = es.eigenvectors().col(0);
  out.eigenvalues = es.eigenvalues();
  out.max_distance = 0.0;
  for (const auto& p : pts) out.max_distance = std::max(out.max_distance, std::abs((p - c).dot(out.normal)));
  return out;
}

}  // namespace

std::vector<double> ComputeSmoothness(const ScanCloud& cloud, const PlaneFeatureOptions& options) {
  std::vector<double> c(cloud.points.size(), NAN);
  if (!cloud.has_ring) return c;
  const auto rings = IndicesByRing(cloud, false);
  for (const auto& ring : rings) {
    const RingNorms norms = NormsOf(cloud, ring);
    for (int k = 0; k < static_cast<int>(ring.size()); ++k) {
      c[ring[k]] = SmoothnessAt(cloud, ring, norms, k, options);
    }
  }
  return c;
}

std::vector<int> VoxelDownsample(const std::vector<Eigen::Vector3d>& points, double voxel_size_m) {
  std::vector<int> out;
  if (!(voxel_size_m > 0.0)) {
    out.resize(points.size());
    std::iota(out.begin(), out.end(), 0);
    return out;
  }
  using Key = std::tuple<int64_t, int64_t, int64_t>;
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::vector<int> members;
  };
  std::map<Key, Cell> cells;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Eigen::Vector3d& p = points[i];
    const Key key{static_cast<int64_t>(std::floor(p.x() / voxel_size_m)),
                  static_cast<int64_t>(std::floor(p.y() / voxel_size_m)),
                  static_cast<int64_t>(std::floor(p.z() / voxel_size_m))};
    Cell& cell = cells[key];
    cell.sum += p;
    cell.members.push_back(i);
  }
  out.reserve(cells.size());
  for (const auto& [key, cell] : cells) {
    const Eigen::Vector3d centroid = cell.sum / static_cast<double>(cell.members.size());
    int best = cell.members.front();
    double best_d = INFINITY;
    for (int i : cell.members) {
      const double d = (points[i] - centroid).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    out.push_back(best);
  }
  std::sort(out.begin(), out.end());
  return out;
}

PlanarFeatures ExtractPlanarFeatures(const ScanCloud& cloud, const PlaneFeatureOptions& o) {
  PlanarFeatures out;
  out.stats.num_input = cloud.points.size();
  if (!cloud.has_ring || cloud.num_rings <= 0 || !o.IsValid(nullptr)) return out;
  const int w = o.curvature_half_window;
  const auto rings = IndicesByRing(cloud, false);
  const int num_rings = static_cast<int>(rings.size());

  // Per-ring k-d trees (for the patch's other rings) and each point's position in its ring.
  std::vector<RingTree> trees(num_rings);
  std::vector<int> pos_in_ring(cloud.points.size(), -1);
  for (int r = 0; r < num_rings; ++r) {
    trees[r].points.reserve(rings[r].size());
    for (int k = 0; k < static_cast<int>(rings[r].size()); ++k) {
      trees[r].points.push_back(cloud.points[rings[r][k]].p_lidar_m);
      pos_in_ring[rings[r][k]] = k;
    }
    trees[r].tree = std::make_unique<PointKdTree>(&trees[r].points);
  }

  std::vector<Eigen::Vector3d> patch;
  auto add_ring_window = [&](int r, int k, int half) {
    const int m = static_cast<int>(rings[r].size());
    for (int j = std::max(0, k - half); j <= std::min(m - 1, k + half); ++j) patch.push_back(trees[r].points[j]);
  };

  std::vector<int> candidates;
  std::vector<std::pair<double, int>> order;
  for (int r = 0; r < num_rings; ++r) {
    const auto& ring = rings[r];
    const int m = static_cast<int>(ring.size());
    if (m < 2 * w + 1) continue;
    std::vector<double> c(m, NAN);
    const RingNorms norms = NormsOf(cloud, ring);
    for (int k = w; k < m - w; ++k) {
      const double range = norms.range_m[k];
      if (range < o.min_range_m || range > o.max_range_m) continue;
      c[k] = SmoothnessAt(cloud, ring, norms, k, o);
    }
    std::vector<char> blocked(m, 0);
    const int usable = m - 2 * w;
    for (int s = 0; s < o.sectors_per_ring; ++s) {
      const int begin = w + usable * s / o.sectors_per_ring;
      const int end = w + usable * (s + 1) / o.sectors_per_ring;
      // Ascending smoothness, ties in ring order: (c, k) pairs sort like a stable sort on c.
      order.clear();
      for (int k = begin; k < end; ++k) {
        if (std::isfinite(c[k]) && c[k] <= o.max_smoothness) order.emplace_back(c[k], k);
      }
      std::sort(order.begin(), order.end());
      int picked = 0;
      for (const auto& entry : order) {
        const int k = entry.second;
        if (picked >= o.max_per_sector) break;
        if (blocked[k]) continue;
        candidates.push_back(ring[k]);
        ++picked;
        for (int j = std::max(0, k - w); j <= std::min(m - 1, k + w); ++j) blocked[j] = 1;
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());  // firing order: deterministic output
  out.stats.num_candidates = candidates.size();

  std::vector<Eigen::Vector3d> points, normals;
  std::vector<int> source;
  for (int idx : candidates) {
    const ScanPoint& sp = cloud.points[idx];
    const int r = sp.ring;
    const int k = pos_in_ring[idx];
    std::array<int, 2> others{r - 1, r + 1};
    if (r == 0) others = {1, 2};
    if (r == num_rings - 1) others = {r - 2, r - 1};
    std::array<uint32_t, 2> nn{0, 0};
    double reach2 = 0.0;  // squared distance to the farther of the two other rings
    bool ok = true;
    for (int i = 0; i < 2; ++i) {
      const int q = others[i];
      if (q < 0 || q >= num_rings || trees[q].points.empty()) {
        ok = false;
        break;
      }
      double d2 = 0.0;
      if (trees[q].tree->Knn(sp.p_lidar_m, 1, &nn[i], &d2) != 1 || d2 > o.patch_radius_m * o.patch_radius_m) {
        ok = false;
        break;
      }
      reach2 = std::max(reach2, d2);
    }
    if (ok) {
      // Ring windows at least half as long as the other rings are far: on the ground the rings
      // lie 0.2-1.5 m apart while 2w+1 columns span 0.1-0.4 m, and such a patch (three short
      // parallel strokes) failed the spread or thinness test (94 % of the ground candidates of
      // urban_canyon_1; walls, whose rings are ~8 columns apart, keep w).
      const auto& rp = trees[r].points;
      const double step = (rp[k + w] - rp[k - w]).norm() / (2.0 * w);  // column spacing
      int half = w;
      if (step > 0.0) {
        half = static_cast<int>(std::min<double>(o.max_patch_half_window,
                                                 std::ceil(0.5 * std::sqrt(reach2) / step)));
        half = std::max(half, w);
      }
      patch.clear();
      add_ring_window(r, k, half);
      for (int i = 0; i < 2; ++i) add_ring_window(others[i], static_cast<int>(nn[i]), half);
      const PatchPlane plane = FitPatch(patch);
      const Eigen::Vector3d& l = plane.eigenvalues;
      ok = l(0) <= o.max_plane_ratio * l(1) && l(1) >= o.min_spread_ratio * l(2) &&
           plane.max_distance <= o.max_patch_distance_m;
      if (ok) {
        Eigen::Vector3d n = plane.normal;
        if (n.dot(sp.p_lidar_m) > 0.0) n = -n;  // towards the sensor
        points.push_back(sp.p_lidar_m);
        normals.push_back(n);
        source.push_back(idx);
      }
    }
    if (!ok) ++out.stats.num_rejected_patch;
  }

  const std::vector<int> keep = VoxelDownsample(points, o.voxel_size_m);
  out.stats.num_rejected_voxel = points.size() - keep.size();
  for (int i : keep) {
    out.points_lidar_m.push_back(points[i]);
    out.normals_lidar.push_back(normals[i]);
    out.source_index.push_back(source[i]);
  }
  out.stats.num_features = out.points_lidar_m.size();
  return out;
}

}  // namespace canyon::lidar
