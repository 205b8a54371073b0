// The sliding-window LIO on a synthetic box room (walls, floor and ceiling of a hall) with an
// exact IMU: moving at constant velocity it must follow the true motion; bad input (NaN and
// backwards IMU samples, empty / NaN / backwards sweeps, sweeps past the IMU) is skipped and
// counted, never a crash.
#include <cmath>

#include <gtest/gtest.h>

#include "core/geodesy.h"
#include "estimator/lio/lio_estimator.h"
#include "estimator/lio/so3.h"
#include "tests/lio/ring_sweep.h"

namespace canyon::lio {
namespace {

constexpr int64_t kT0Ns = 1'300'000'000'000'000'000;  // some GPST
const Eigen::Vector3d kG(0.0, 0.0, -9.79);
const Eigen::Vector3d kWie(0.0, 6.7e-5, 2.8e-5);
const Eigen::Quaterniond kQ = ExpQ(Eigen::Vector3d(0.0, 0.0, 0.3));  // body -> ENU, constant
const Eigen::Vector3d kP0(0.0, 0.0, 1.5);
const Eigen::Vector3d kLidarInBody(0.0, 0.0, 0.28);

Eigen::Vector3d TruePosition(double t_s, const Eigen::Vector3d& v) { return kP0 + v * t_s; }

// Distance along d from o to the inside of the box [lo, hi].
double RayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
              const Eigen::Vector3d& hi) {
  double t = 1e9;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 1e-9) t = std::min(t, (hi[a] - o[a]) / d[a]);
    if (d[a] < -1e-9) t = std::min(t, (lo[a] - o[a]) / d[a]);
  }
  return t;
}

// Entry distance along d from o into the closed box [lo, hi] (1e9: missed).
double EnterBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                const Eigen::Vector3d& hi) {
  double tmin = 0, tmax = 1e9;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return 1e9;
      continue;
    }
    double t1 = (lo[a] - o[a]) / d[a], t2 = (hi[a] - o[a]) / d[a];
    if (t1 > t2) std::swap(t1, t2);
    tmin = std::max(tmin, t1);
    tmax = std::min(tmax, t2);
  }
  return tmin < tmax && tmin > 0 ? tmin : 1e9;
}

// A closed box moving at a constant velocity through the room (a bus).
struct MovingBox {
  Eigen::Vector3d lo0, hi0;  // at t = 0
  Eigen::Vector3d v_mps;
};

lidar::ScanCloud Sweep(int index, const Eigen::Vector3d& v, const MovingBox* bus = nullptr) {
  const Eigen::Vector3d lo(-30, -8, 0), hi(45, 11, 7);
  const Eigen::Vector3d pillar_lo(6, 3, 0), pillar_hi(8, 5, 7);  // breaks the symmetry along x
  return testing::RingSweep(
      index, kT0Ns, kQ, [&v](double t) { return Eigen::Vector3d(TruePosition(t, v) + kQ * kLidarInBody); },
      [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t) {
        double r = std::min(RayBox(o, d, lo, hi), EnterBox(o, d, pillar_lo, pillar_hi));
        if (bus != nullptr) {
          r = std::min(r, EnterBox(o, d, bus->lo0 + bus->v_mps * t, bus->hi0 + bus->v_mps * t));
        }
        return r;
      });
}

std::vector<imu::ImuSample> Imu(double duration_s) {
  std::vector<imu::ImuSample> s;
  for (int k = 1; k <= static_cast<int>(duration_s * 100); ++k) {
    imu::ImuSample x;
    x.time = GpsTime::FromNs(kT0Ns + k * 10'000'000LL);
    x.f_body_mps2 = kQ.conjugate() * (-kG);
    x.w_body_radps = kQ.conjugate() * kWie;
    s.push_back(x);
  }
  return s;
}

KeyframeState Init(const Eigen::Vector3d& v) {
  KeyframeState s;
  s.t = GpsTime::FromNs(kT0Ns);
  s.p_enu_m() = kP0;
  s.q_enu_body() = kQ;
  s.v_enu_mps() = v;
  return s;
}

LioOptions Options() {
  LioOptions o;
  o.window_keyframes = 3;  // marginalises within the test
  o.keyframe_interval_s = 0.3;
  return o;
}

TEST(LioEstimator, FollowsConstantVelocityMotionInABoxRoom) {
  const Eigen::Vector3d v(2.0, 0.5, 0.0);
  LioEstimator est(Options(), Imu(3.0), kG, kWie);
  est.Initialize(Init(v));
  std::optional<LioFrame> last;
  for (int i = 0; i < 25; ++i) {
    auto f = est.ProcessSweep(Sweep(i, v));
    ASSERT_TRUE(f) << "sweep " << i;
    last = f;
  }
  const double t = last->time - GpsTime::FromNs(kT0Ns);
  EXPECT_NEAR(t, 2.5, 1e-9);
  const Eigen::Vector3d err = last->state.p_enu_m() - TruePosition(t, v);
  EXPECT_LT(err.norm(), 0.03) << err.transpose();
  // 0.23 deg: measured 0.034 deg with the Cauchy loss, 0.13 deg with Huber (the MTi-10-class
  // gyro noise leaves the attitude to the walls; Huber let the wrong matches at the room's edges
  // pull).
  EXPECT_LT(LogQ(kQ.conjugate() * last->state.q_enu_body()).norm(), 4e-3);
  EXPECT_LT((last->state.v_enu_mps() - v).norm(), 0.05);
  EXPECT_GT(last->matches, 100);
  EXPECT_GE(est.stats().marginalisations, 2);
  EXPECT_EQ(est.stats().imu_only_frames, 0);
}

// A bus (12 x 2.5 x 3.5 m) drives past 2.5 m beside the LiDAR, against the car's direction
// at 6 m/s: up to a third of the returns sit on it, and its front and back faces move against
// the room. Huber (bounded influence) lets the whole bus pull: measured 0.69 m of error after
// 2.5 s; Cauchy (redescending) keeps 0.071 m (without the bus: below 0.03 m, the test above).
double PositionErrorWithBus(RobustLoss loss) {
  const Eigen::Vector3d v(2.0, 0.5, 0.0);
  const Eigen::Vector3d v_bus = -6.0 * v.normalized();
  const Eigen::Vector3d side = Eigen::Vector3d(-v.y(), v.x(), 0.0).normalized();
  // The bus centre passes the car's t = 1.2 s position at t = 1.2 s, 2.5 m to the side.
  const Eigen::Vector3d c = TruePosition(1.2, v) + 2.5 * side - v_bus * 1.2;
  const MovingBox bus{c - Eigen::Vector3d(6.0, 1.25, 1.5), c + Eigen::Vector3d(6.0, 1.25, 2.0), v_bus};
  LioOptions o = Options();
  o.lidar_loss = loss;
  LioEstimator est(o, Imu(3.0), kG, kWie);
  est.Initialize(Init(v));
  std::optional<LioFrame> last;
  for (int i = 0; i < 25; ++i) {
    auto f = est.ProcessSweep(Sweep(i, v, &bus));
    if (!f) return 1e9;
    last = f;
  }
  return (last->state.p_enu_m() - TruePosition(last->time - GpsTime::FromNs(kT0Ns), v)).norm();
}

TEST(LioEstimator, CauchyLossIgnoresABusThatDragsHuber) {
  const double cauchy = PositionErrorWithBus(RobustLoss::kCauchy);
  const double huber = PositionErrorWithBus(RobustLoss::kHuber);
  EXPECT_LT(cauchy, 0.1);
  EXPECT_GT(huber, 5.0 * cauchy) << "the bus no longer pulls Huber: the test lost its point";
}

TEST(LioEstimator, SkipsAndCountsBadInputWithoutCrashing) {
  const Eigen::Vector3d v = Eigen::Vector3d::Zero();
  auto imu = Imu(1.5);
  imu.insert(imu.begin() + 20, imu[10]);  // time going backwards
  imu[40].w_body_radps.x() = std::nan("");
  imu.erase(imu.begin() + 60, imu.begin() + 70);  // a 0.11 s gap
  LioEstimator est(Options(), imu, kG, kWie);
  EXPECT_EQ(est.stats().imu_backwards_samples, 1);
  EXPECT_EQ(est.stats().imu_nonfinite_samples, 1);
  EXPECT_EQ(est.stats().imu_gaps, 1);
  est.Initialize(Init(v));
  int processed = 0;
  for (int i = 0; i < 8; ++i) {
    lidar::ScanCloud c = Sweep(i, v);
    if (i == 2) c.points.clear();                                   // empty
    if (i == 3) c.points[5].p_lidar_m.x() = std::nan("");          // one NaN point
    if (i == 5) c.points.resize(20);                                // too few points
    processed += est.ProcessSweep(c).has_value();
    if (i == 4) processed += est.ProcessSweep(Sweep(4, v)).has_value();  // repeated: backwards
  }
  processed += est.ProcessSweep(Sweep(30, v)).has_value();  // past the IMU end
  EXPECT_EQ(est.stats().skipped_empty_sweeps, 2);
  EXPECT_EQ(est.stats().nan_points_dropped, 1);
  EXPECT_EQ(est.stats().skipped_backwards_sweeps, 1);
  EXPECT_EQ(est.stats().skipped_sweeps_without_imu, 1);
  EXPECT_EQ(processed, 6);
  // And the estimator kept running correctly: a later sweep still sits at the true pose.
  auto f = est.ProcessSweep(Sweep(12, v));
  ASSERT_TRUE(f);
  EXPECT_LT((f->state.p_enu_m() - kP0).norm(), 0.03);
}

}  // namespace
}  // namespace canyon::lio
