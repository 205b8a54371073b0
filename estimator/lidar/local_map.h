// The local feature map: planar features of recent keyframes in ENU, a uniform grid over all of
// them (point_grid.h; rebuilt on every AddKeyframe / RemoveKeyframe / Update), and the plane
// correspondence of a query point (the paper's Sec. III-C, eq. 21):
//   - the k nearest map points within max_neighbour_distance_m,
//   - least-squares plane (centroid + eigenvector of the smallest covariance eigenvalue),
//     accepted when l1 <= max_plane_ratio * l2, l2 >= min_spread_ratio * l3 and every
//     neighbour is within max_plane_fit_m of the plane,
//   - p_a, p_b, p_c: three well-spread neighbours (the nearest, the farthest from it, the one
//     farthest from their line) projected onto the fitted plane, so that
//     n = ((p_a - p_b) x (p_a - p_c)) / |(p_a - p_b) x (p_a - p_c)|
//     (the paper's garbled eq. 21 in its intended form) is the fitted plane's normal, and the
//     point-to-plane distance is (p - p_a) . n.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace canyon::lidar {

struct LocalMapOptions {
  int k_neighbours = 5;
  double max_neighbour_distance_m = 1.5;
  double max_plane_ratio = 0.05;   // l1 / l2
  double min_spread_ratio = 0.02;  // l2 / l3
  double max_plane_fit_m = 0.1;    // every neighbour within this of the plane
  double voxel_size_m = 0.0;       // downsampling of each added keyframe; 0 = off
  bool IsValid(std::string* why) const;
};

struct PlaneMatch {
  Eigen::Vector3d p_a_enu_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_b_enu_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_c_enu_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_enu = Eigen::Vector3d::UnitZ();  // unit, eq. 21
  double distance_m = 0.0;       // signed (p - p_a) . n of the query point
  double fit_rms_m = 0.0;        // rms distance of the neighbours to the plane
  Eigen::Vector3d eigenvalues_m2 = Eigen::Vector3d::Zero();  // ascending
};

class LocalFeatureMap {
 public:
  explicit LocalFeatureMap(const LocalMapOptions& options = {});
  ~LocalFeatureMap();
  LocalFeatureMap(LocalFeatureMap&&) noexcept;
  LocalFeatureMap& operator=(LocalFeatureMap&&) noexcept;
  LocalFeatureMap(const LocalFeatureMap&) = delete;
  LocalFeatureMap& operator=(const LocalFeatureMap&) = delete;

  // Replaces a keyframe already stored under `id`. Rebuilds the grid.
  void AddKeyframe(int64_t id, std::vector<Eigen::Vector3d> points_enu_m);
  // False when `id` is not stored. Rebuilds the grid.
  bool RemoveKeyframe(int64_t id);
  // Adds (or replaces) `add_id` and removes `remove_ids` (absent ids are ignored) with ONE
  // rebuild of the grid: the sliding map of the LIO (a new keyframe in, the oldest out).
  void Update(int64_t add_id, std::vector<Eigen::Vector3d> points_enu_m,
              const std::vector<int64_t>& remove_ids);
  void Clear();

  size_t NumKeyframes() const { return keyframes_.size(); }
  size_t NumPoints() const;
  std::vector<int64_t> KeyframeIds() const;
  const LocalMapOptions& options() const { return options_; }

  // True and `match` filled when a valid plane is found near p_enu_m. Thread-safe (const).
  bool FindPlane(const Eigen::Vector3d& p_enu_m, PlaneMatch* match) const;

 private:
  struct Cloud;
  void Store(int64_t id, std::vector<Eigen::Vector3d> points_enu_m);  // no rebuild
  void Rebuild();

  LocalMapOptions options_;
  std::map<int64_t, std::vector<Eigen::Vector3d>> keyframes_;
  std::unique_ptr<Cloud> cloud_;  // all keyframes' points, concatenated, and their grid
};

// The plane test alone (what FindPlane does on its neighbours): exposed for tests and reuse.
bool FitPlane(const std::vector<Eigen::Vector3d>& neighbours_enu_m, const Eigen::Vector3d& query_enu_m,
              const LocalMapOptions& options, PlaneMatch* match);

}  // namespace canyon::lidar
