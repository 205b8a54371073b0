// A synthetic 16-ring LiDAR sweep for the LIO tests: rings at -15 to +15 deg in 2 deg steps,
// 900 columns over 0.1 s, each column fired from where the LiDAR is at its time.
#pragma once

#include <cmath>
#include <functional>

#include <Eigen/Geometry>

#include "core/geodesy.h"
#include "estimator/lidar/scan_cloud.h"

namespace canyon::lio::testing {

// `origin(t)`: the LiDAR's ENU position t seconds after t0_ns; `range(o, d, t)`: the distance along
// the unit ENU direction d from o to the scene (beyond 80 m: no return). The LiDAR frame is
// q_enu_lidar times the ENU frame.
inline lidar::ScanCloud RingSweep(int index, int64_t t0_ns, const Eigen::Quaterniond& q_enu_lidar,
                                  const std::function<Eigen::Vector3d(double)>& origin,
                                  const std::function<double(const Eigen::Vector3d&, const Eigen::Vector3d&, double)>& range) {
  lidar::ScanCloud c;
  c.start_gpst_ns = t0_ns + index * 100'000'000LL;
  c.sweep_period_s = 0.1;
  c.num_rings = 16;
  c.has_ring = true;
  c.has_time = true;
  const int columns = 900;
  for (int col = 0; col < columns; ++col) {
    const double dt = 0.1 * col / columns;
    const double t = index * 0.1 + dt;
    const Eigen::Vector3d o = origin(t);
    for (int ring = 0; ring < 16; ++ring) {
      const double el = (-15.0 + 2.0 * ring) * kDegToRad, az = -2.0 * kPi * col / columns;
      const Eigen::Vector3d d_l(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const double r = range(o, q_enu_lidar * d_l, t);
      if (r > 80.0) continue;
      lidar::ScanPoint p;
      p.p_lidar_m = r * d_l;
      p.time_offset_s = dt;
      p.ring = ring;
      c.points.push_back(p);
    }
  }
  return c;
}

}  // namespace canyon::lio::testing
