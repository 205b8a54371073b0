#include "estimator/tdla/nlos_map.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include <nanoflann.hpp>

namespace canyon::tdla {

struct NlosMap::Tree {
  struct Cloud {
    std::vector<Eigen::Vector3d> pts;
    size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(size_t i, size_t d) const { return pts[i][static_cast<int>(d)]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
      return false;
    }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                    Cloud, 3>;
  Cloud cloud;
  std::unique_ptr<Index> index;
};

NlosMap::NlosMap(const NlosMapOptions& options) : options_(options) {}
NlosMap::~NlosMap() = default;

namespace {

std::vector<Eigen::Vector3d> VoxelDownsample(const std::vector<Eigen::Vector3d>& pts, double voxel) {
  if (!(voxel > 0)) return pts;
  std::unordered_set<uint64_t> seen;
  std::vector<Eigen::Vector3d> out;
  out.reserve(pts.size() / 4 + 1);
  for (const Eigen::Vector3d& p : pts) {
    if (!p.allFinite()) continue;
    const auto c = [&](double x) {
      return static_cast<uint64_t>(static_cast<int64_t>(std::floor(x / voxel)) + (1 << 20)) &
             0x1FFFFF;
    };
    const uint64_t key = (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
    if (seen.insert(key).second) out.push_back(p);
  }
  return out;
}

}  // namespace

void NlosMap::AddKeyframe(int64_t id, const MapPose& pose,
                          const std::vector<Eigen::Vector3d>& points_body_m) {
  keyframes_[id] = {pose, VoxelDownsample(points_body_m, options_.voxel_size_m)};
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

void NlosMap::Rebuild() {
  tree_ = std::make_unique<Tree>();
  max_up_m_ = -1e300;
  for (const auto& [id, k] : keyframes_) {
    const Eigen::Matrix3d R = k.pose.q_enu_body.normalized().toRotationMatrix();
    for (const Eigen::Vector3d& p : k.points_body_m) {
      tree_->cloud.pts.push_back(R * p + k.pose.p_enu_m);
      max_up_m_ = std::max(max_up_m_, tree_->cloud.pts.back().z());
    }
  }
  if (!tree_->cloud.pts.empty()) {
    tree_->index = std::make_unique<Tree::Index>(3, tree_->cloud,
                                                 nanoflann::KDTreeSingleIndexAdaptorParams(16));
  }
  dirty_ = false;
}

bool NlosMap::IsBlocked(const Eigen::Vector3d& p_antenna_enu_m, const Eigen::Vector3d& los_enu) {
  if (dirty_) Rebuild();
  if (!tree_->index) return false;
  const double el = std::asin(std::clamp(los_enu.z() / los_enu.norm(), -1.0, 1.0));
  if (el < options_.min_elevation_deg * 3.14159265358979323846 / 180.0) return false;
  const Eigen::Vector3d u = los_enu.normalized();
  const size_t k = static_cast<size_t>(options_.min_neighbours);
  std::vector<uint32_t> idx(k);
  std::vector<double> d2(k);
  const double r2 = options_.radius_m * options_.radius_m;
  for (double s = options_.start_distance_m; s <= options_.max_distance_m; s += options_.step_m) {
    Eigen::Vector3d q = p_antenna_enu_m + s * u;
    if (q.z() > max_up_m_ + options_.radius_m) {
      if (!options_.extend_walls_upward) break;
      // Test at the top of the map: a wall seen up to there is taken to continue upwards.
      q.z() = max_up_m_;
      if (q.z() < p_antenna_enu_m.z() + options_.wall_min_height_m) break;
    }
    const size_t found = tree_->index->knnSearch(q.data(), k, idx.data(), d2.data());
    if (found == k && d2[k - 1] <= r2) return true;
  }
  return false;
}

Eigen::Vector3d NlosMap::LosFromAzEl(double azimuth_rad, double elevation_rad) {
  return {std::cos(elevation_rad) * std::sin(azimuth_rad),
          std::cos(elevation_rad) * std::cos(azimuth_rad), std::sin(elevation_rad)};
}

}  // namespace canyon::tdla
