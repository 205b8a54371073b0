// The sliding-window LIO down a long, featureless street (two 15 m walls 14 m apart, the road,
// open sky) at 7 m/s with an exact IMU. Nothing along the street is observable by the LiDAR, so
// the IMU must carry the along-track motion; the ground must hold height and pitch, or the map
// the LIO builds from its own poses turns into a ramp, and on a ramp every ground factor ties
// the along-track position to the height (docs/lio.md "Ground patches").
#include <cmath>

#include <gtest/gtest.h>

#include "core/geodesy.h"
#include "estimator/lio/lio_estimator.h"
#include "tests/lio/ring_sweep.h"

namespace canyon::lio {
namespace {

constexpr int64_t kT0Ns = 1'300'000'000'000'000'000;  // some GPST
const Eigen::Vector3d kG(0.0, 0.0, -9.79);
const Eigen::Vector3d kV(0.0, 7.0, 0.0);  // north along the street; body forward = y
const Eigen::Vector3d kP0(0.0, 0.0, 1.5);
const Eigen::Vector3d kLidarInBody(0.0, 0.0, 0.28);  // LidarExtrinsic's default
constexpr double kHalfWidthM = 7.0, kWallHeightM = 15.0;

// Range along the unit direction d from o to the road or a wall (1e9: sky).
double StreetRange(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double r = 1e9;
  if (d.z() < -1e-9) r = -o.z() / d.z();
  if (std::abs(d.x()) > 1e-9) {
    const double t = ((d.x() > 0 ? kHalfWidthM : -kHalfWidthM) - o.x()) / d.x();
    if (o.z() + t * d.z() <= kWallHeightM) r = std::min(r, t);
  }
  return r;
}

lidar::ScanCloud Sweep(int index) {
  return testing::RingSweep(
      index, kT0Ns, Eigen::Quaterniond::Identity(),
      [](double t) { return Eigen::Vector3d(kP0 + kV * t + kLidarInBody); },
      [](const Eigen::Vector3d& o, const Eigen::Vector3d& d, double) { return StreetRange(o, d); });
}

struct StreetError {
  double along_m = 0.0, height_m = 0.0, pitch_deg = 0.0;
};

// Drives the street for `duration_s` with the ground patches' widest ring window `patch`.
StreetError Drive(int patch, double duration_s) {
  std::vector<imu::ImuSample> imu;
  for (int k = 1; k <= static_cast<int>((duration_s + 0.5) * 100); ++k) {
    imu::ImuSample s;
    s.time = GpsTime::FromNs(kT0Ns + k * 10'000'000LL);
    s.f_body_mps2 = -kG;
    s.w_body_radps = Eigen::Vector3d::Zero();
    imu.push_back(s);
  }
  LioOptions o;
  o.features.max_patch_half_window = patch;
  o.earth_rotation = false;
  LioEstimator est(o, imu, kG, Eigen::Vector3d::Zero());
  KeyframeState init;
  init.t = GpsTime::FromNs(kT0Ns);
  init.p_enu_m() = kP0;
  init.v_enu_mps() = kV;
  est.Initialize(init);
  std::optional<LioFrame> last;
  for (int i = 0; i < static_cast<int>(duration_s * 10); ++i) {
    if (auto f = est.ProcessSweep(Sweep(i))) last = f;
  }
  if (!last) return {1e9, 1e9, 1e9};
  const double t = last->time - GpsTime::FromNs(kT0Ns);
  const Eigen::Vector3d err = last->state.p_enu_m() - (kP0 + kV * t);
  const Eigen::Vector3d forward = last->state.q_enu_body() * Eigen::Vector3d::UnitY();
  return {err.y(), err.z(), std::asin(forward.z()) * kRadToDeg};
}

// Measured over 25 s (175 m): the fixed ring windows (5 columns each side, the extractor before
// session 13) leave few ground factors among the wall ones; the height and pitch wander, and the
// LIO stops: -172 m along the street, +0.01 m height. The widened windows (15): +3.8 m along,
// -0.13 m height, -0.11 deg pitch.
TEST(LioCorridor, WidenedGroundPatchesCarryTheCarDownAFeaturelessStreet) {
  const StreetError fixed = Drive(lidar::PlaneFeatureOptions{}.curvature_half_window, 25.0);
  const StreetError widened = Drive(15, 25.0);
  EXPECT_LT(std::abs(widened.along_m), 8.0);
  EXPECT_LT(std::abs(widened.height_m), 0.3);
  EXPECT_LT(std::abs(widened.pitch_deg), 0.3);
  EXPECT_GT(std::abs(fixed.along_m), 5.0 * std::abs(widened.along_m))
      << "the fixed windows no longer stall: the test lost its point";
}

}  // namespace
}  // namespace canyon::lio
