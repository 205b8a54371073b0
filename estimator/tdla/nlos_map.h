// LiDAR-aided NLOS detection on a sliding-window point-cloud map (the paper's Sec. III-B,
// after its ref. [20]).
//
// The map holds the point clouds of the last n_NL keyframes in their body frames together with
// each keyframe's pose; the ENU map is rebuilt from the current poses, so when the global pose
// graph corrects the poses (pose_graph.h) the map follows them ("drift-free PCM"); with
// --nlos-map drifted the poses are left as the LIO gave them. Classification of a satellite:
// from the antenna p_r,t^EN, step along the line of sight u (ENU unit vector) by step_m from
// start_distance_m to max_distance_m (or until the search point is above the highest map
// point + radius_m); if at any step at least min_neighbours map points lie within radius_m,
// the satellite is blocked (NLOS). Our addition: above the highest map point of an open-topped
// wall column (its top cut by the LiDAR's upper field of view, tdla_options.h) the line of
// sight is blocked too. The map points sit in a uniform grid (nlos_map.cc).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/tdla/tdla_options.h"

namespace canyon::tdla {

struct MapPose {
  Eigen::Vector3d p_enu_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_enu_body = Eigen::Quaterniond::Identity();
};

// Outcome of a line-of-sight test: clear, blocked by map points (the paper's search), or
// blocked only above the top of an open-topped wall column (a guess: see cn0_template.h).
enum class LosClass { kClear, kBlocked, kBlockedAboveMap };

class NlosMap {
 public:
  explicit NlosMap(const NlosMapOptions& options);
  ~NlosMap();
  NlosMap(const NlosMap&) = delete;
  NlosMap& operator=(const NlosMap&) = delete;

  // Adds a keyframe (points in the body frame, voxel-downsampled here; top_ring[i] when point
  // i came from the LiDAR's highest beam, empty = none did); drops the oldest when more than
  // window_keyframes are held. Ids must increase.
  void AddKeyframe(int64_t id, const MapPose& pose, const std::vector<Eigen::Vector3d>& points_body_m,
                   const std::vector<bool>& top_ring = {});
  // New poses for held keyframes (others ignored). The ENU map is rebuilt at the next query.
  void UpdatePoses(const std::map<int64_t, MapPose>& poses);

  size_t NumKeyframes() const { return keyframes_.size(); }
  // Id of the oldest held keyframe (INT64_MIN when empty).
  int64_t FirstId() const { return keyframes_.empty() ? INT64_MIN : keyframes_.begin()->first; }
  size_t NumPoints() const;

  // The line of sight from p_antenna along u (unit, ENU) against the map.
  LosClass Classify(const Eigen::Vector3d& p_antenna_enu_m, const Eigen::Vector3d& los_enu);
  // Classify() != kClear.
  bool IsBlocked(const Eigen::Vector3d& p_antenna_enu_m, const Eigen::Vector3d& los_enu) {
    return Classify(p_antenna_enu_m, los_enu) != LosClass::kClear;
  }
  // The map plane near q (ENU): the k nearest map points, all within max_distance_m of q and
  // within max_deviation_m of their least-squares plane; p_a = their centroid, n = the unit
  // normal (the smallest principal axis). False when the map has no such plane there.
  bool NearestPlane(const Eigen::Vector3d& q_enu_m, int k, double max_distance_m,
                    double max_deviation_m, Eigen::Vector3d* p_a_enu_m, Eigen::Vector3d* n_enu);
  // ENU unit vector of azimuth (clockwise from north) and elevation.
  static Eigen::Vector3d LosFromAzEl(double azimuth_rad, double elevation_rad);

 private:
  struct Keyframe {
    MapPose pose;
    std::vector<Eigen::Vector3d> points_body_m;
    std::vector<bool> top_ring;
  };
  struct Column {
    double top_m = -1e300;  // highest point (ENU up)
    bool open = false;      // that point came from the top ring
    int count = 0;
  };
  struct Cloud;
  void Rebuild();
  uint64_t ColumnKey(double e, double n) const;

  NlosMapOptions options_;
  std::map<int64_t, Keyframe> keyframes_;
  std::unique_ptr<Cloud> cloud_;
  bool dirty_ = true;
  double max_up_m_ = 0.0;
  std::unordered_map<uint64_t, Column> columns_;
};

}  // namespace canyon::tdla
