#include "estimator/tdla/nlos_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "estimator/lidar/point_grid.h"

namespace canyon::tdla {

struct NlosMap::Cloud {
  std::vector<Eigen::Vector3d> pts;
  lidar::PointGrid grid;  // over pts, cell = the search radius
};

NlosMap::NlosMap(const NlosMapOptions& options) : options_(options) {}
NlosMap::~NlosMap() = default;

namespace {

// Keeps the first point of every voxel; a kept point is a top-ring point when any point of its
// voxel is.
void VoxelDownsample(const std::vector<Eigen::Vector3d>& pts, const std::vector<bool>& top,
                     double voxel, std::vector<Eigen::Vector3d>* out_pts, std::vector<bool>* out_top) {
  const bool has_top = top.size() == pts.size();
  std::unordered_map<uint64_t, size_t> seen;
  out_pts->clear();
  out_top->clear();
  out_pts->reserve(voxel > 0 ? pts.size() / 4 + 1 : pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d& p = pts[i];
    if (!p.allFinite()) continue;
    const bool t = has_top && top[i];
    if (voxel > 0) {
      const auto c = [&](double x) {
        return static_cast<uint64_t>(static_cast<int64_t>(std::floor(x / voxel)) + (1 << 20)) &
               0x1FFFFF;
      };
      const uint64_t key = (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
      auto [it, inserted] = seen.emplace(key, out_pts->size());
      if (!inserted) {
        if (t) (*out_top)[it->second] = true;
        continue;
      }
    }
    out_pts->push_back(p);
    out_top->push_back(t);
  }
}

}  // namespace

void NlosMap::AddKeyframe(int64_t id, const MapPose& pose,
                          const std::vector<Eigen::Vector3d>& points_body_m,
                          const std::vector<bool>& top_ring) {
  Keyframe& k = keyframes_[id];
  k.pose = pose;
  VoxelDownsample(points_body_m, top_ring, options_.voxel_size_m, &k.points_body_m, &k.top_ring);
  while (static_cast<int>(keyframes_.size()) > options_.window_keyframes) {
    keyframes_.erase(keyframes_.begin());
  }
  dirty_ = true;
}

void NlosMap::UpdatePoses(const std::map<int64_t, MapPose>& poses) {
  for (const auto& [id, pose] : poses) {
    auto it = keyframes_.find(id);
    if (it == keyframes_.end()) continue;
    it->second.pose = pose;
    dirty_ = true;
  }
}

size_t NlosMap::NumPoints() const {
  size_t n = 0;
  for (const auto& [id, k] : keyframes_) n += k.points_body_m.size();
  return n;
}

uint64_t NlosMap::ColumnKey(double e, double n) const {
  const auto c = [&](double x) {
    return static_cast<uint64_t>(static_cast<int64_t>(std::floor(x / options_.column_cell_m)) +
                                 (int64_t{1} << 31)) & 0xFFFFFFFFULL;
  };
  return (c(e) << 32) | c(n);
}

void NlosMap::Rebuild() {
  if (!cloud_) cloud_ = std::make_unique<Cloud>();  // kept: its buffers serve the next rebuild
  cloud_->pts.clear();
  max_up_m_ = -1e300;
  columns_.clear();
  cloud_->pts.reserve(NumPoints());
  for (const auto& [id, k] : keyframes_) {
    const Eigen::Matrix3d R = k.pose.q_enu_body.normalized().toRotationMatrix();
    for (size_t i = 0; i < k.points_body_m.size(); ++i) {
      const Eigen::Vector3d q = R * k.points_body_m[i] + k.pose.p_enu_m;
      cloud_->pts.push_back(q);
      max_up_m_ = std::max(max_up_m_, q.z());
      if (!options_.open_top_columns) continue;
      Column& c = columns_[ColumnKey(q.x(), q.y())];
      ++c.count;
      if (q.z() > c.top_m) {
        c.top_m = q.z();
        c.open = k.top_ring[i];
      }
    }
  }
  cloud_->grid.Build(&cloud_->pts, options_.radius_m);
  dirty_ = false;
}

LosClass NlosMap::Classify(const Eigen::Vector3d& p_antenna_enu_m, const Eigen::Vector3d& los_enu) {
  if (dirty_) Rebuild();
  if (cloud_->pts.empty()) return LosClass::kClear;
  const double el = std::asin(std::clamp(los_enu.z() / los_enu.norm(), -1.0, 1.0));
  if (el < options_.min_elevation_deg * 3.14159265358979323846 / 180.0) return LosClass::kClear;
  const Eigen::Vector3d u = los_enu.normalized();
  const int k = options_.min_neighbours;
  const double min_wall_top = p_antenna_enu_m.z() + options_.wall_min_height_m;
  bool above_open_column = false;
  for (double s = options_.start_distance_m; s <= options_.max_distance_m; s += options_.step_m) {
    const Eigen::Vector3d q = p_antenna_enu_m + s * u;
    const bool below_map_top = q.z() <= max_up_m_ + options_.radius_m;
    if (below_map_top) {
      if (cloud_->grid.AtLeastWithinRadius(q, k)) return LosClass::kBlocked;
    }
    if (options_.open_top_columns) {
      if (above_open_column) {
        if (!below_map_top) break;  // only a map hit could still change the verdict
        continue;
      }
      auto it = columns_.find(ColumnKey(q.x(), q.y()));
      if (it != columns_.end()) {
        const Column& c = it->second;
        above_open_column = c.open && c.count >= options_.min_column_points && q.z() > c.top_m &&
                            c.top_m >= min_wall_top;
      }
    } else if (!below_map_top) {
      break;
    }
  }
  return above_open_column ? LosClass::kBlockedAboveMap : LosClass::kClear;
}

bool NlosMap::NearestPlane(const Eigen::Vector3d& q_enu_m, int k, double max_distance_m,
                           double max_deviation_m, Eigen::Vector3d* p_a_enu_m,
                           Eigen::Vector3d* n_enu) {
  if (dirty_) Rebuild();
  if (cloud_->pts.empty() || k < 3) return false;
  std::vector<uint32_t> idx(static_cast<size_t>(k));
  std::vector<double> d2(static_cast<size_t>(k));
  if (cloud_->grid.NearestWithin(q_enu_m, k, max_distance_m, idx.data(), d2.data()) < k) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (uint32_t i : idx) mean += cloud_->pts[i];
  mean /= static_cast<double>(k);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (uint32_t i : idx) {
    const Eigen::Vector3d d = cloud_->pts[i] - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.info() != Eigen::Success) return false;
  const Eigen::Vector3d n = eig.eigenvectors().col(0);  // eigenvalues ascending
  // Collinear points (less than 1 cm rms across the line) span no plane.
  if (!(eig.eigenvalues()(1) > 1e-4 * k)) return false;
  for (uint32_t i : idx) {
    if (std::abs((cloud_->pts[i] - mean).dot(n)) > max_deviation_m) return false;
  }
  *p_a_enu_m = mean;
  *n_enu = n.normalized();
  return true;
}

Eigen::Vector3d NlosMap::LosFromAzEl(double azimuth_rad, double elevation_rad) {
  return {std::cos(elevation_rad) * std::sin(azimuth_rad),
          std::cos(elevation_rad) * std::cos(azimuth_rad), std::sin(elevation_rad)};
}

}  // namespace canyon::tdla
