// Vehicles along the route: parked ones at the left kerb (Hong Kong drives on the left), moving
// ones in the lane to the right of the drive path, driving the other way at one common speed (so
// they never run into each other), evenly spread along the loop with some jitter. Their lane is
// the parallel curve of the path the ego vehicle really drives (the rounded corners of
// sim::RoutePath), so the two lane centres are lane_offset_m apart everywhere: on the mitred
// waypoint polyline the ego's rounded right turns cut through the inner lane and drove the ego's
// LiDAR through an oncoming bus (urban_canyon_2, t = 56 s, until session 6).
//
// Sizes: double-decker bus 11.6 x 2.5 x 4.4 m (e.g. the Alexander Dennis Enviro500 used in
// Hong Kong: 11.3-12.8 m long, 2.55 m wide, 4.4 m tall); truck 8.0 x 2.5 x 3.4 m (a medium
// goods vehicle: 2.2 m cab of 3.0 m height, 5.8 m box of 3.4 m).
// Body frame of a vehicle: x forward, y left, z up, origin on the ground under its centre.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/config/city_config.h"
#include "core/random.h"
#include "scenes/city_geometry.h"
#include "scenes/city_model.h"

namespace canyon::scenes {

struct VehicleSize {
  double length_m, width_m, height_m;
};
VehicleSize SizeOf(VehicleKind kind);

// Poses and tracks only (no meshes, object ids 0). `corridor` is the route (points and the
// half width of each segment); `closed` when the route is a loop; `drive_path` the ego's path
// sampled densely (empty: the corridor's polyline stands in for it).
std::vector<Vehicle> PlaceVehicles(const config::VehicleOptions& options, const Corridor& corridor,
                                   bool closed, const std::vector<Eigen::Vector2d>& drive_path,
                                   RandomStream& rng);

// Half the distance between the axles of a moving vehicle (VehicleTrack::half_wheelbase_m):
// 0.3 of its length (a double-decker's wheelbase is ~6-7 m of 11.6 m).
double HalfWheelbaseOf(double length_m);

// The polyline offset by `offset_m` to the left (negative: right), mitred at the corners.
std::vector<Eigen::Vector2d> OffsetPolyline(const std::vector<Eigen::Vector2d>& points,
                                            double offset_m, bool closed);

}  // namespace canyon::scenes
