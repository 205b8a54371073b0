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
// the satellite is blocked (NLOS). nanoflann stays in nlos_map.cc.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/tdla/tdla_options.h"

namespace canyon::tdla {

struct MapPose {
  Eigen::Vector3d p_enu_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_enu_body = Eigen::Quaterniond::Identity();
};

class NlosMap {
 public:
  explicit NlosMap(const NlosMapOptions& options);
  ~NlosMap();
  NlosMap(const NlosMap&) = delete;
  NlosMap& operator=(const NlosMap&) = delete;

  // Adds a keyframe (points in the body frame, voxel-downsampled here); drops the oldest when
  // more than window_keyframes are held. Ids must increase.
  void AddKeyframe(int64_t id, const MapPose& pose, const std::vector<Eigen::Vector3d>& points_body_m);
  // New poses for held keyframes (others ignored). The ENU map is rebuilt at the next query.
  void UpdatePoses(const std::map<int64_t, MapPose>& poses);

  size_t NumKeyframes() const { return keyframes_.size(); }
  // Id of the oldest held keyframe (INT64_MIN when empty).
  int64_t FirstId() const { return keyframes_.empty() ? INT64_MIN : keyframes_.begin()->first; }
  size_t NumPoints() const;

  // True when the line of sight from p_antenna along u (unit, ENU) is blocked by the map.
  bool IsBlocked(const Eigen::Vector3d& p_antenna_enu_m, const Eigen::Vector3d& los_enu);
  // ENU unit vector of azimuth (clockwise from north) and elevation.
  static Eigen::Vector3d LosFromAzEl(double azimuth_rad, double elevation_rad);

 private:
  struct Keyframe {
    MapPose pose;
    std::vector<Eigen::Vector3d> points_body_m;
  };
  struct Tree;
  void Rebuild();

  NlosMapOptions options_;
  std::map<int64_t, Keyframe> keyframes_;
  std::unique_ptr<Tree> tree_;
  bool dirty_ = true;
  double max_up_m_ = 0.0;
};

}  // namespace canyon::tdla
