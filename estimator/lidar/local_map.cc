#include "estimator/lidar/local_map.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Eigenvalues>

#include "estimator/lidar/plane_features.h"
#include "estimator/lidar/point_grid.h"

namespace canyon::lidar {

bool LocalMapOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (k_neighbours < 3 || k_neighbours > 64) return fail("k_neighbours must be in [3, 64]");
  if (!(max_neighbour_distance_m > 0.0)) return fail("max_neighbour_distance_m must be > 0");
  if (!(max_plane_ratio > 0.0 && max_plane_ratio < 1.0)) return fail("max_plane_ratio must be in (0, 1)");
  if (!(min_spread_ratio >= 0.0 && min_spread_ratio < 1.0)) return fail("min_spread_ratio must be in [0, 1)");
  if (!(max_plane_fit_m > 0.0)) return fail("max_plane_fit_m must be > 0");
  if (!(voxel_size_m >= 0.0)) return fail("voxel_size_m must be >= 0");
  return true;
}

// The points live beside their grid on the heap, so moving the map keeps the grid valid.
struct LocalFeatureMap::Cloud {
  std::vector<Eigen::Vector3d> points;
  PointGrid grid;  // over points
};

LocalFeatureMap::LocalFeatureMap(const LocalMapOptions& options) : options_(options) {}
LocalFeatureMap::~LocalFeatureMap() = default;
LocalFeatureMap::LocalFeatureMap(LocalFeatureMap&&) noexcept = default;
LocalFeatureMap& LocalFeatureMap::operator=(LocalFeatureMap&&) noexcept = default;

void LocalFeatureMap::AddKeyframe(int64_t id, std::vector<Eigen::Vector3d> points_enu_m) {
  Store(id, std::move(points_enu_m));
  Rebuild();
}

void LocalFeatureMap::Update(int64_t add_id, std::vector<Eigen::Vector3d> points_enu_m,
                             const std::vector<int64_t>& remove_ids) {
  for (int64_t id : remove_ids) keyframes_.erase(id);
  Store(add_id, std::move(points_enu_m));
  Rebuild();
}

void LocalFeatureMap::Store(int64_t id, std::vector<Eigen::Vector3d> points_enu_m) {
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(points_enu_m.size());
  for (const Eigen::Vector3d& p : points_enu_m) {
    if (p.allFinite()) kept.push_back(p);
  }
  if (options_.voxel_size_m > 0.0) {
    std::vector<Eigen::Vector3d> down;
    for (int i : VoxelDownsample(kept, options_.voxel_size_m)) down.push_back(kept[i]);
    kept = std::move(down);
  }
  keyframes_[id] = std::move(kept);
}

bool LocalFeatureMap::RemoveKeyframe(int64_t id) {
  if (keyframes_.erase(id) == 0) return false;
  Rebuild();
  return true;
}

void LocalFeatureMap::Clear() {
  keyframes_.clear();
  Rebuild();
}

std::vector<int64_t> LocalFeatureMap::KeyframeIds() const {
  std::vector<int64_t> ids;
  for (const auto& [id, pts] : keyframes_) ids.push_back(id);
  return ids;
}

size_t LocalFeatureMap::NumPoints() const { return cloud_ ? cloud_->points.size() : 0; }

void LocalFeatureMap::Rebuild() {
  if (!cloud_) cloud_ = std::make_unique<Cloud>();  // kept: its buffers serve the next rebuild
  cloud_->points.clear();
  for (const auto& [id, pts] : keyframes_) cloud_->points.insert(cloud_->points.end(), pts.begin(), pts.end());
  // Cells of 0.5 m: most queries on walls and ground find their k neighbours in the first ring
  // (measured on 60 s of urban_canyon_1: 1.5 m cells spent 15 % more in the searches).
  cloud_->grid.Build(&cloud_->points, std::min(options_.max_neighbour_distance_m, 0.5));
}

bool FitPlane(const std::vector<Eigen::Vector3d>& nb, const Eigen::Vector3d& query,
              const LocalMapOptions& o, PlaneMatch* match) {
  const int k = static_cast<int>(nb.size());
  if (k < 3) return false;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : nb) c += p;
  c /= k;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : nb) cov += (p - c) * (p - c).transpose();
  cov /= k;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d l = es.eigenvalues();
  if (!(l(2) > 0.0)) return false;
  if (!(l(0) <= o.max_plane_ratio * l(1)) || !(l(1) >= o.min_spread_ratio * l(2))) return false;
  const Eigen::Vector3d n_fit = es.eigenvectors().col(0).normalized();
  double sum2 = 0.0;
  for (const auto& p : nb) {
    const double d = (p - c).dot(n_fit);
    if (std::abs(d) > o.max_plane_fit_m) return false;
    sum2 += d * d;
  }
  // Three well-spread neighbours: a = nearest to the query (nb[0]: neighbours come nearest first),
  // b = farthest from a, c = farthest from the line a-b; all projected onto the fitted plane.
  auto project = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(p - (p - c).dot(n_fit) * n_fit); };
  const Eigen::Vector3d& a = nb[0];
  int ib = 1;
  for (int i = 1; i < k; ++i) {
    if ((nb[i] - a).squaredNorm() > (nb[ib] - a).squaredNorm()) ib = i;
  }
  const Eigen::Vector3d ab = (nb[ib] - a).normalized();
  int ic = -1;
  double best = -1.0;
  for (int i = 1; i < k; ++i) {
    if (i == ib) continue;
    const Eigen::Vector3d d = nb[i] - a;
    const double off = (d - d.dot(ab) * ab).squaredNorm();
    if (off > best) {
      best = off;
      ic = i;
    }
  }
  if (ic < 0) return false;
  PlaneMatch m;
  m.p_a_enu_m = project(a);
  m.p_b_enu_m = project(nb[ib]);
  m.p_c_enu_m = project(nb[ic]);
  // The paper's eq. 21 (intended form): n = ((p_a - p_b) x (p_a - p_c)) / |...|.
  const Eigen::Vector3d cross = (m.p_a_enu_m - m.p_b_enu_m).cross(m.p_a_enu_m - m.p_c_enu_m);
  const double cross_norm = cross.norm();
  if (!(cross_norm > 1e-12)) return false;
  m.n_enu = cross / cross_norm;
  m.distance_m = (query - m.p_a_enu_m).dot(m.n_enu);
  m.fit_rms_m = std::sqrt(sum2 / k);
  m.eigenvalues_m2 = l;
  *match = m;
  return true;
}

bool LocalFeatureMap::FindPlane(const Eigen::Vector3d& p_enu_m, PlaneMatch* match) const {
  if (!cloud_ || cloud_->points.empty() || !p_enu_m.allFinite()) return false;
  const int k = std::clamp(options_.k_neighbours, 3, 64);
  uint32_t idx[64];
  double d2[64];
  const int found = cloud_->grid.NearestWithin(p_enu_m, k, options_.max_neighbour_distance_m, idx, d2);
  if (found < k) return false;
  std::vector<Eigen::Vector3d> nb;
  nb.reserve(found);
  for (int i = 0; i < found; ++i) nb.push_back(cloud_->points[idx[i]]);
  return FitPlane(nb, p_enu_m, options_, match);
}

}  // namespace canyon::lidar
