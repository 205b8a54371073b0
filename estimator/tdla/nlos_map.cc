#include "estimator/tdla/nlos_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include <Eigen/Eigenvalues>

namespace canyon::tdla {

// A uniform grid over the ENU map points (cell edge a hair above the search radius, so that
// every point within the radius of a query lies in the 3 x 3 x 3 cells around it): built in
// linear time, where a k-d tree's build took most of the map's time (the map is re-placed after
// every batch of keyframes). Cells live in an open-addressing hash table; each holds a range of
// `order`, the point indices sorted by cell (ascending within a cell).
struct NlosMap::Tree {
  struct Slot {
    uint64_t key = kEmpty;
    uint32_t begin = 0, count = 0;
  };
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  std::vector<Eigen::Vector3d> pts;
  std::vector<uint32_t> order;
  std::vector<Slot> slots;  // size a power of two
  double cell_m = 1.0;

  static int64_t Coord(double x, double cell) { return static_cast<int64_t>(std::floor(x / cell)); }
  static uint64_t Key(int64_t i, int64_t j, int64_t k) {
    const auto c = [](int64_t v) { return static_cast<uint64_t>(v + (int64_t{1} << 20)) & 0x1FFFFF; };
    return (c(i) << 42) | (c(j) << 21) | c(k);
  }
  size_t Probe(uint64_t key) const {  // the slot holding key, or the empty slot where it goes
    uint64_t h = key * 0x9E3779B97F4A7C15ULL;
    h ^= h >> 29;
    const size_t mask = slots.size() - 1;
    size_t i = static_cast<size_t>(h) & mask;
    while (slots[i].key != key && slots[i].key != kEmpty) i = (i + 1) & mask;
    return i;
  }
  void Build(double cell) {
    cell_m = cell;
    size_t cap = 16;
    while (cap < 2 * pts.size()) cap <<= 1;
    slots.assign(cap, Slot{});
    std::vector<uint32_t> slot_of(pts.size());
    for (size_t n = 0; n < pts.size(); ++n) {
      const Eigen::Vector3d& p = pts[n];
      const uint64_t key = Key(Coord(p.x(), cell), Coord(p.y(), cell), Coord(p.z(), cell));
      const size_t i = Probe(key);
      slots[i].key = key;
      ++slots[i].count;
      slot_of[n] = static_cast<uint32_t>(i);
    }
    uint32_t next = 0;
    for (Slot& sl : slots) {
      sl.begin = next;
      next += sl.count;
      sl.count = 0;
    }
    order.resize(pts.size());
    for (size_t n = 0; n < pts.size(); ++n) {
      Slot& sl = slots[slot_of[n]];
      order[sl.begin + sl.count++] = static_cast<uint32_t>(n);
    }
  }
  // Squared distance in the order nanoflann's L2 adaptor summed it (the k-d tree before).
  static double Dist2(const Eigen::Vector3d& q, const Eigen::Vector3d& p) {
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double d = q[i] - p[i];
      d2 += d * d;
    }
    return d2;
  }
  // Calls f(index, squared distance) for every point in the cells within `reach` cells of q's
  // cell; f returns false to stop. False when stopped.
  template <class F>
  bool ForEachNear(const Eigen::Vector3d& q, int reach, F&& f) const {
    const int64_t ci = Coord(q.x(), cell_m), cj = Coord(q.y(), cell_m), ck = Coord(q.z(), cell_m);
    for (int64_t i = ci - reach; i <= ci + reach; ++i) {
      for (int64_t j = cj - reach; j <= cj + reach; ++j) {
        for (int64_t k = ck - reach; k <= ck + reach; ++k) {
          const Slot& sl = slots[Probe(Key(i, j, k))];
          if (sl.key == kEmpty) continue;
          for (uint32_t m = sl.begin; m < sl.begin + sl.count; ++m) {
            if (!f(order[m], Dist2(q, pts[order[m]]))) return false;
          }
        }
      }
    }
    return true;
  }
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
  tree_ = std::make_unique<Tree>();
  max_up_m_ = -1e300;
  columns_.clear();
  tree_->pts.reserve(NumPoints());
  for (const auto& [id, k] : keyframes_) {
    const Eigen::Matrix3d R = k.pose.q_enu_body.normalized().toRotationMatrix();
    for (size_t i = 0; i < k.points_body_m.size(); ++i) {
      const Eigen::Vector3d q = R * k.points_body_m[i] + k.pose.p_enu_m;
      tree_->pts.push_back(q);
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
  // 1e-9 above the radius: a point at exactly the radius stays within the neighbouring cells
  // whatever the rounding of x / cell.
  tree_->Build(options_.radius_m * (1.0 + 1e-9));
  dirty_ = false;
}

LosClass NlosMap::Classify(const Eigen::Vector3d& p_antenna_enu_m, const Eigen::Vector3d& los_enu) {
  if (dirty_) Rebuild();
  if (tree_->pts.empty()) return LosClass::kClear;
  const double el = std::asin(std::clamp(los_enu.z() / los_enu.norm(), -1.0, 1.0));
  if (el < options_.min_elevation_deg * 3.14159265358979323846 / 180.0) return LosClass::kClear;
  const Eigen::Vector3d u = los_enu.normalized();
  const int k = options_.min_neighbours;
  const double r2 = options_.radius_m * options_.radius_m;
  const double min_wall_top = p_antenna_enu_m.z() + options_.wall_min_height_m;
  bool above_open_column = false;
  for (double s = options_.start_distance_m; s <= options_.max_distance_m; s += options_.step_m) {
    const Eigen::Vector3d q = p_antenna_enu_m + s * u;
    const bool below_map_top = q.z() <= max_up_m_ + options_.radius_m;
    if (below_map_top) {
      // At least k map points within the radius (the k-th nearest within it).
      int found = 0;
      const bool all = tree_->ForEachNear(q, 1, [&](uint32_t, double d2) {
        found += d2 <= r2 ? 1 : 0;
        return found < k;
      });
      if (!all) return LosClass::kBlocked;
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
  if (tree_->pts.empty() || k < 3) return false;
  // The k nearest points within max_distance_m, nearest first (ties by index). The cells next
  // to q's hold every point within the radius (the cell edge); when k of them lie that close
  // they are the k nearest, else the search widens to max_distance_m.
  const double max_d2 = max_distance_m * max_distance_m;
  std::vector<std::pair<double, uint32_t>> near;
  const auto search = [&](int reach, double within2) {
    near.clear();
    tree_->ForEachNear(q_enu_m, reach, [&](uint32_t i, double d2) {
      if (d2 <= within2) near.emplace_back(d2, i);
      return true;
    });
    if (near.size() < static_cast<size_t>(k)) return false;
    std::partial_sort(near.begin(), near.begin() + k, near.end());
    return true;
  };
  const double r2 = options_.radius_m * options_.radius_m;
  if (!search(1, std::min(r2, max_d2))) {
    const int reach = static_cast<int>(std::ceil(max_distance_m / tree_->cell_m * (1.0 + 1e-9)));
    if (max_d2 <= r2 || !search(std::max(reach, 1), max_d2)) return false;
  }
  std::vector<uint32_t> idx(static_cast<size_t>(k));
  for (int i = 0; i < k; ++i) idx[i] = near[i].second;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (uint32_t i : idx) mean += tree_->pts[i];
  mean /= static_cast<double>(k);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (uint32_t i : idx) {
    const Eigen::Vector3d d = tree_->pts[i] - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.info() != Eigen::Success) return false;
  const Eigen::Vector3d n = eig.eigenvectors().col(0);  // eigenvalues ascending
  // Collinear points (less than 1 cm rms across the line) span no plane.
  if (!(eig.eigenvalues()(1) > 1e-4 * k)) return false;
  for (uint32_t i : idx) {
    if (std::abs((tree_->pts[i] - mean).dot(n)) > max_deviation_m) return false;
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
