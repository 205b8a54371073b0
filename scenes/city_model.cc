#include "scenes/city_model.h"

#include <algorithm>
#include <cmath>

namespace canyon::scenes {

const char* VehicleKindName(VehicleKind k) { return k == VehicleKind::kBus ? "bus" : "truck"; }

std::vector<double> VehicleTrack::CumulativeArc() const {
  const size_t n = points_enu_m.size();
  std::vector<double> arc(1, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) arc.push_back(arc.back() + (points_enu_m[i + 1] - points_enu_m[i]).norm());
  if (closed && n > 2) arc.push_back(arc.back() + (points_enu_m.front() - points_enu_m.back()).norm());
  return arc;
}

void VehicleTrack::Finalize() { arc_m_ = CumulativeArc(); }

bool VehicleTrack::ArcCached() const {
  const size_t n = points_enu_m.size();
  return !arc_m_.empty() && arc_m_.size() == n + (closed && n > 2 ? 1 : 0);
}

double VehicleTrack::Length() const { return ArcCached() ? arc_m_.back() : CumulativeArc().back(); }

Eigen::Vector2d VehicleTrack::PointAt(double s) const {
  const size_t n = points_enu_m.size();
  if (n == 0) return Eigen::Vector2d::Zero();
  if (n == 1) return points_enu_m.front();
  std::vector<double> local;
  const std::vector<double>& arc = ArcCached() ? arc_m_ : (local = CumulativeArc());
  const double total = arc.back();
  if (closed && total > 0.0) {
    s = std::fmod(s, total);
    if (s < 0.0) s += total;
  } else {
    s = std::clamp(s, 0.0, total);
  }
  // Segment i runs from arc[i] to arc[i + 1]; the closing segment ends at point 0.
  size_t i = static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  i = std::clamp<size_t>(i, 1, arc.size() - 1) - 1;
  const Eigen::Vector2d& a = points_enu_m[i];
  const Eigen::Vector2d& b = points_enu_m[(i + 1) % n];
  const double len = arc[i + 1] - arc[i];
  return len > 0.0 ? Eigen::Vector2d(a + (b - a) * ((s - arc[i]) / len)) : a;
}

Eigen::Isometry3d VehicleTrack::PoseAt(double t_s) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (points_enu_m.size() < 2) return T;
  const double s = start_distance_m + speed_mps * t_s;
  // The axles; a tangent from +-5 cm when the wheelbase is 0 (or the chord degenerates).
  const double a = std::max(half_wheelbase_m, 0.05);
  const Eigen::Vector2d rear = PointAt(s - a), front = PointAt(s + a);
  Eigen::Vector2d dir = front - rear;
  Eigen::Vector2d centre = half_wheelbase_m > 0.0 ? Eigen::Vector2d(0.5 * (rear + front)) : PointAt(s);
  if (!(dir.norm() > 1e-9)) dir = Eigen::Vector2d::UnitX();
  T.linear() = Eigen::AngleAxisd(std::atan2(dir.y(), dir.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(centre.x(), centre.y(), 0.0);
  return T;
}

TriangleMesh City::ExportMesh(double t_s) const {
  TriangleMesh out = static_mesh;
  for (const Vehicle& v : vehicles) {
    if (!v.moving) continue;
    TriangleMesh m = v.mesh_body;
    const Eigen::Isometry3d T = v.track.PoseAt(t_s);
    for (Eigen::Vector3d& p : m.vertices_enu_m) p = T * p;
    out.Append(m);
  }
  return out;
}

double City::MeanStreetWidth() const {
  double sum = 0.0, len = 0.0;
  for (const Street& s : streets) {
    sum += s.width_m * s.Length();
    len += s.Length();
  }
  return len > 0.0 ? sum / len : 0.0;
}

}  // namespace canyon::scenes
