#include "scenes/city_vehicles.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace canyon::scenes {
namespace {

Eigen::Vector2d LeftNormal(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

Eigen::Isometry3d Pose2d(const Eigen::Vector2d& p, const Eigen::Vector2d& dir) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(std::atan2(dir.y(), dir.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
  return T;
}

}  // namespace

VehicleSize SizeOf(VehicleKind kind) {
  return kind == VehicleKind::kBus ? VehicleSize{11.6, 2.5, 4.4} : VehicleSize{8.0, 2.5, 3.4};
}

std::vector<Eigen::Vector2d> OffsetPolyline(const std::vector<Eigen::Vector2d>& pts, double off,
                                            bool closed) {
  // `pts` of a closed route repeat the first point at the end; work on the distinct points.
  std::vector<Eigen::Vector2d> p = pts;
  if (closed && p.size() > 2 && (p.front() - p.back()).norm() < 1e-9) p.pop_back();
  const size_t n = p.size();
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < n; ++i) {
    const bool has_prev = closed || i > 0, has_next = closed || i + 1 < n;
    const Eigen::Vector2d d_in = has_prev ? (p[i] - p[(i + n - 1) % n]).normalized() : Eigen::Vector2d();
    const Eigen::Vector2d d_out = has_next ? (p[(i + 1) % n] - p[i]).normalized() : Eigen::Vector2d();
    Eigen::Vector2d shift;
    if (has_prev && has_next) {
      const Eigen::Vector2d n0 = LeftNormal(d_in), n1 = LeftNormal(d_out);
      const double c = 1.0 + n0.dot(n1);
      shift = c > 0.1 ? Eigen::Vector2d((n0 + n1) * (off / c)) : Eigen::Vector2d(n1 * off);
    } else {
      shift = LeftNormal(has_prev ? d_in : d_out) * off;
    }
    out.push_back(p[i] + shift);
  }
  return out;
}

double HalfWheelbaseOf(double length_m) { return 0.3 * length_m; }

std::vector<Vehicle> PlaceVehicles(const config::VehicleOptions& o, const Corridor& corridor,
                                   bool closed, const std::vector<Eigen::Vector2d>& drive_path,
                                   RandomStream& rng) {
  std::vector<Vehicle> out;
  const std::vector<Eigen::Vector2d>& pts = corridor.points;
  if (pts.size() < 2) return out;
  std::vector<double> seg_len;
  double total = 0.0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    seg_len.push_back((pts[i + 1] - pts[i]).norm());
    total += seg_len.back();
  }
  // Parked: away from the corners (15 m), not overlapping each other.
  std::vector<VehicleKind> parked(o.parked_buses, VehicleKind::kBus);
  parked.insert(parked.end(), o.parked_trucks, VehicleKind::kTruck);
  std::vector<Eigen::Vector2d> taken;
  for (VehicleKind kind : parked) {
    const VehicleSize sz = SizeOf(kind);
    for (int attempt = 0; attempt < 64; ++attempt) {
      double s = rng.Uniform(0.0, total);
      size_t i = 0;
      while (i + 1 < seg_len.size() && s > seg_len[i]) s -= seg_len[i++];
      if (s < 15.0 || seg_len[i] - s < 15.0) continue;
      const Eigen::Vector2d d = (pts[i + 1] - pts[i]) / seg_len[i];
      const double lateral = corridor.half_width_m[i] - 0.3 - 0.5 * sz.width_m;
      const Eigen::Vector2d c = pts[i] + d * s + LeftNormal(d) * lateral;
      bool clash = false;
      for (const Eigen::Vector2d& t : taken) clash = clash || (t - c).norm() < sz.length_m + 2.0;
      if (clash) continue;
      taken.push_back(c);
      Vehicle v;
      v.kind = kind;
      v.length_m = sz.length_m;
      v.width_m = sz.width_m;
      v.height_m = sz.height_m;
      v.T_body_to_enu = Pose2d(c, d);
      out.push_back(std::move(v));
      break;
    }
  }
  // Moving: the reversed drive path offset to its left (the other carriageway), one speed for all.
  std::vector<VehicleKind> moving(o.moving_buses, VehicleKind::kBus);
  moving.insert(moving.end(), o.moving_trucks, VehicleKind::kTruck);
  if (moving.empty()) return out;
  const std::vector<Eigen::Vector2d>& lane_of = drive_path.size() >= 2 ? drive_path : pts;
  std::vector<Eigen::Vector2d> reversed(lane_of.rbegin(), lane_of.rend());
  VehicleTrack track;
  track.points_enu_m = OffsetPolyline(reversed, o.lane_offset_m, closed);
  track.closed = closed;
  track.Finalize();
  track.speed_mps = o.moving_speed_mps.min == o.moving_speed_mps.max
                        ? o.moving_speed_mps.min
                        : rng.Uniform(o.moving_speed_mps.min, o.moving_speed_mps.max);
  const double len = track.Length();
  for (size_t k = 0; k < moving.size(); ++k) {
    const VehicleSize sz = SizeOf(moving[k]);
    Vehicle v;
    v.kind = moving[k];
    v.length_m = sz.length_m;
    v.width_m = sz.width_m;
    v.height_m = sz.height_m;
    v.moving = true;
    v.track = track;
    v.track.half_wheelbase_m = HalfWheelbaseOf(sz.length_m);
    v.track.start_distance_m = (static_cast<double>(k) + rng.Uniform(0.0, 0.5)) * len / moving.size();
    v.T_body_to_enu = v.track.PoseAt(0.0);
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace canyon::scenes
