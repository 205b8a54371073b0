// What the city builder produces: one static mesh plus the objects it is made of.
//
// Frames: local ENU (m) of the scene origin; z = 0 is the street level. Object ids in the mesh
// match the ids here (0 = ground). Moving vehicles are not in static_mesh: each has its own mesh
// in its body frame (x forward, y left, z up; origin on the ground at the vehicle centre) and a
// track, for the Embree instancing; ExportMesh() adds them at t = 0.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "scenes/mesh.h"

namespace canyon::scenes {

struct Building {
  uint32_t object_id = 0;
  std::vector<Eigen::Vector2d> footprint_enu_m;  // counter-clockwise, simple
  double height_m = 0.0;                         // roof of the highest part above street level
  bool has_podium = false;
  double podium_height_m = 0.0;
  std::vector<Eigen::Vector2d> tower_footprint_enu_m;  // empty without a podium
  bool glass = false;                                  // glass facades (tower, or whole building)
};

struct Tree {
  uint32_t object_id = 0;
  Eigen::Vector2d p_enu_m = Eigen::Vector2d::Zero();  // trunk position
  double trunk_height_m = 0.0;                         // crown bottom above the ground
  double crown_radius_m = 0.0;                         // horizontal semi-axis
  double crown_height_m = 0.0;                         // vertical extent
  Eigen::Vector2d crown_center_enu_m = Eigen::Vector2d::Zero();
};

enum class VehicleKind : uint8_t { kBus, kTruck };
const char* VehicleKindName(VehicleKind k);

// A polyline the vehicle drives along at constant speed (wrapping around when closed). The body
// is placed like a real vehicle's: its rear and front axles on the track, half_wheelbase_m
// behind and ahead of the arc length s, the body centre halfway between them and x along the
// axle chord. (With the tangent at s instead, an 11.6 m bus on a tight inner corner swings its
// ends 1-2 m off its lane.) half_wheelbase_m = 0: centre on the track, x along its tangent.
struct VehicleTrack {
  std::vector<Eigen::Vector2d> points_enu_m;
  bool closed = false;
  double speed_mps = 0.0;
  double start_distance_m = 0.0;  // arc length at t = 0
  double half_wheelbase_m = 0.0;
  double Length() const;
  // Body-to-ENU pose at t seconds after the scene start (x forward along the track).
  Eigen::Isometry3d PoseAt(double t_s) const;
  // The track's point at arc length s (m; wraps when closed, clamped otherwise).
  Eigen::Vector2d PointAt(double s_m) const;
  // Fills the cumulative arc lengths that make PointAt O(log n); call after setting the points
  // (without it PointAt sums the segments on every call).
  void Finalize();

 private:
  std::vector<double> arc_m_;  // arc length at each point (closed: plus the closing point)
  std::vector<double> CumulativeArc() const;
  bool ArcCached() const;  // arc_m_ matches the points (Finalize was called after they were set)
};

struct Vehicle {
  uint32_t object_id = 0;
  VehicleKind kind = VehicleKind::kBus;
  double length_m = 0.0, width_m = 0.0, height_m = 0.0;
  bool moving = false;
  Eigen::Isometry3d T_body_to_enu = Eigen::Isometry3d::Identity();  // parked pose, or t = 0
  TriangleMesh mesh_body;  // moving vehicles only: the mesh in the body frame
  VehicleTrack track;      // moving vehicles only
};

struct Street {
  Eigen::Vector2d a_enu_m = Eigen::Vector2d::Zero();  // centre line from a to b
  Eigen::Vector2d b_enu_m = Eigen::Vector2d::Zero();
  double width_m = 0.0;  // kerb to kerb
  double Length() const { return (b_enu_m - a_enu_m).norm(); }
};

struct City {
  TriangleMesh static_mesh;  // ground, buildings, trees, parked vehicles
  std::vector<Building> buildings;
  std::vector<Tree> trees;
  std::vector<Vehicle> vehicles;  // parked and moving
  std::vector<Street> streets;

  // static_mesh plus the moving vehicles at time t (s): what the files city.ply / city.glb hold.
  TriangleMesh ExportMesh(double t_s = 0.0) const;
  // Length-weighted mean street width (m); 0 without streets.
  double MeanStreetWidth() const;
};

}  // namespace canyon::scenes
