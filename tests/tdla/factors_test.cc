// 3DLA factors: residuals against closed forms (bracketed DD geometry, corrected interpolation
// weights, lever arm, RINEX Doppler sign), Jacobians against central differences.
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include "estimator/tdla/ambiguity_factor.h"
#include "estimator/tdla/dd_carrier_factor.h"
#include "estimator/tdla/dd_code_factor.h"
#include "estimator/tdla/doppler_factor.h"
#include "estimator/tdla/map_offset_factor.h"
#include "estimator/tdla/virtual_satellite_factor.h"
#include "tests/tdla/tdla_test_util.h"

namespace canyon::tdla {
namespace {

using test::BaseEcef;
using test::Pose;
using test::SatelliteEcef;
using test::TestFrame;
using test::TestLink;

double Range(const Eigen::Vector3d& rcv, const Eigen::Vector3d& sat) {
  return (sat - rcv).norm() + 7.2921151467e-5 / 299792458.0 * (sat.x() * rcv.y() - sat.y() * rcv.x());
}

// DD code measurement generated at a known antenna position (ECEF), with corrections c_s, c_w.
DdCodeMeasurement CodeAt(const Eigen::Vector3d& ant_ecef, double alpha, const Eigen::Vector3d& lever) {
  DdCodeMeasurement m;
  m.link = TestLink(alpha, lever);
  m.s.sat_ecef_m = SatelliteEcef(40, 25);
  m.w.sat_ecef_m = SatelliteEcef(200, 75);
  m.s.rover_range_correction_m = 12.5;
  m.w.rover_range_correction_m = -3.0;
  m.s.base_range_m = Range(BaseEcef(), m.s.sat_ecef_m) + 12.4;
  m.w.base_range_m = Range(BaseEcef(), m.w.sat_ecef_m) - 3.1;
  m.dd_code_m = (Range(ant_ecef, m.s.sat_ecef_m) + 12.5 - m.s.base_range_m) -
                (Range(ant_ecef, m.w.sat_ecef_m) - 3.0 - m.w.base_range_m);
  m.sigma_m = 1.0;
  return m;
}

// A DD carrier on the code measurement's geometry.
DdCarrierMeasurement CarrierOn(const DdCodeMeasurement& geo, double lambda, double sigma_m,
                               double dd_phase_cycles) {
  DdCarrierMeasurement m;
  m.link = geo.link;
  m.s = geo.s;
  m.w = geo.w;
  m.wavelength_m = lambda;
  m.sigma_m = sigma_m;
  m.dd_phase_cycles = dd_phase_cycles;
  return m;
}

TEST(DdCodeFactor, ZeroAtTheInterpolatedAntennaWithCorrectedWeights) {
  const Eigen::Vector3d pk(10, 20, 1), pk1(11, 20.5, 1.1), lever(0.3, -0.2, 1.2);
  auto a = Pose(pk, 0.3), b = Pose(pk1, 0.34);
  const double alpha = 0.25;  // t = t_k + 0.25 (t_k+1 - t_k): 3/4 of p_k, 1/4 of p_k+1
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3 + 0.25 * 0.04, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d ant_enu = 0.75 * pk + 0.25 * pk1 + q * lever;
  const DdCodeMeasurement m = CodeAt(TestFrame().EnuToEcef(ant_enu), alpha, lever);
  EXPECT_NEAR(DdCodeResidual(m, a.data(), b.data()), 0.0, 1e-5);
  // The paper's printed weights (swapped) put the antenna elsewhere: the residual is not zero.
  DdCodeMeasurement swapped = m;
  swapped.link.alpha = 0.75;
  EXPECT_GT(std::abs(DdCodeResidual(swapped, a.data(), b.data())), 0.05);
  // A 0.3 m error on the DD code, sigma 0.5 m: residual 0.6.
  DdCodeMeasurement off = m;
  off.dd_code_m += 0.3;
  off.sigma_m = 0.5;
  EXPECT_NEAR(DdCodeResidual(off, a.data(), b.data()), 0.6, 1e-6);
  // Without the lever arm the residual equals the DD geometry change of the lever arm.
  DdCodeMeasurement no_lever = m;
  no_lever.link.lever_arm_body_m.setZero();
  EXPECT_GT(std::abs(DdCodeResidual(no_lever, a.data(), b.data())), 0.1);
}

TEST(DdCodeFactor, BracketedGeometryClosedForm) {
  // Only the master's rover range changes by +d: the bracketed DD geometry falls by d, so the
  // residual rises by d (the unbracketed print would make it fall).
  const Eigen::Vector3d ant = TestFrame().EnuToEcef(Eigen::Vector3d(5, 5, 2));
  DdCodeMeasurement m = CodeAt(ant, 0.0, Eigen::Vector3d::Zero());
  auto p = Pose(Eigen::Vector3d(5, 5, 2), 0.0);
  m.w.rover_range_correction_m += 0.7;
  EXPECT_NEAR(DdCodeResidual(m, p.data(), p.data()), 0.7, 1e-6);
}

TEST(DdCodeFactor, JacobiansMatchNumeric) {
  const Eigen::Vector3d lever(0.3, -0.2, 1.2);
  DdCodeMeasurement m = CodeAt(TestFrame().EnuToEcef(Eigen::Vector3d(3, 4, 5)), 0.4, lever);
  auto a = Pose(Eigen::Vector3d(10, 20, 1), 0.3, 0.05), b = Pose(Eigen::Vector3d(11, 21, 1), 0.35);
  std::unique_ptr<ceres::CostFunction> c(CreateDdCodeFactor(m));
  const double err = test::MaxJacobianError(*c, {a.data(), b.data()},
                                            [&] { return DdCodeResidual(m, a.data(), b.data()); },
                                            1e-3);
  EXPECT_LT(err, 1e-5);
  std::unique_ptr<ceres::CostFunction> one(CreateDdCodeFactor(m, true));
  m.link.alpha = 0.0;
  const double err1 = test::MaxJacobianError(*one, {a.data()},
                                             [&] { return DdCodeResidual(m, a.data(), a.data()); },
                                             1e-3);
  EXPECT_LT(err1, 1e-5);
}

TEST(DdCarrierFactor, AmbiguityInCyclesAndJacobians) {
  const double lambda = 0.190293672798365;
  const Eigen::Vector3d lever(0.0, 0.1, 0.9);
  const Eigen::Vector3d ant = TestFrame().EnuToEcef(Eigen::Vector3d(7, -3, 2) +
                                                    Eigen::Vector3d(0.0, 0.1, 0.9));
  const DdCodeMeasurement geo = CodeAt(ant, 0.0, lever);
  DdCarrierMeasurement m = CarrierOn(geo, lambda, 0.01, geo.dd_code_m / lambda + 17.0);  // N_DD 17
  auto p = Pose(Eigen::Vector3d(7, -3, 2), 0.0);
  EXPECT_NEAR(DdCarrierResidual(m, p.data(), p.data(), 17.0), 0.0, 1e-5);
  EXPECT_NEAR(DdCarrierResidual(m, p.data(), p.data(), 18.0), -lambda / 0.01, 1e-4);
  EXPECT_NEAR(DdCarrierAmbiguityAt(m, p.data(), p.data()), 17.0, 1e-7);

  m.sigma_m = 1.0;
  m.link.alpha = 0.6;
  auto a = Pose(Eigen::Vector3d(10, 20, 1), 0.3), b = Pose(Eigen::Vector3d(11, 21, 1.2), 0.25, 0.02);
  double n = 16.3;
  std::unique_ptr<ceres::CostFunction> c(CreateDdCarrierFactor(m));
  const double err = test::MaxJacobianError(
      *c, {a.data(), b.data(), &n}, [&] { return DdCarrierResidual(m, a.data(), b.data(), n); },
      1e-3);
  EXPECT_LT(err, 1e-5);
}

TEST(DopplerFactor, RinexSignApproachingSatelliteIsPositive) {
  const LocalFrame f = TestFrame();
  DopplerMeasurement m;
  m.link = TestLink(0.0, Eigen::Vector3d::Zero());
  m.sat_ecef_m = SatelliteEcef(90, 30);
  const Eigen::Vector3d rcv = f.EnuToEcef(Eigen::Vector3d::Zero());
  const Eigen::Vector3d e = (m.sat_ecef_m - rcv).normalized();
  m.sat_vel_ecef_mps = -800.0 * e;  // approaching at 800 m/s
  m.wavelength_m = 0.19029367;
  m.sigma_mps = 1.0;
  const double drift = 30.0;  // c * ddt_r (m/s)
  // Pseudorange rate -800 + 30 (+ a tiny Sagnac rate): RINEX Doppler +770 / lambda.
  const double sagnac_rate = 7.2921151467e-5 / 299792458.0 *
                             (m.sat_vel_ecef_mps.x() * rcv.y() - m.sat_vel_ecef_mps.y() * rcv.x());
  m.doppler_hz = -(-800.0 + drift + sagnac_rate) / m.wavelength_m;
  EXPECT_GT(m.doppler_hz, 0.0);
  auto p = Pose(Eigen::Vector3d::Zero(), 0.0);
  std::array<double, 9> sb{};
  EXPECT_NEAR(DopplerResidual(m, p.data(), p.data(), sb.data(), sb.data(), drift), 0.0, 1e-6);
  // The receiver moving 2 m/s east towards a satellite in the east: the modelled range rate
  // falls by 2 cos(30 deg), so the residual (measured - modelled) rises by that much.
  sb[0] = 2.0;
  EXPECT_NEAR(DopplerResidual(m, p.data(), p.data(), sb.data(), sb.data(), drift),
              2.0 * std::cos(30.0 * kDegToRad), 1e-3);
}

TEST(DopplerFactor, JacobiansMatchNumeric) {
  DopplerMeasurement m;
  m.link = TestLink(0.3, Eigen::Vector3d(0.2, 0.1, 1.0));
  m.sat_ecef_m = SatelliteEcef(130, 40);
  m.sat_vel_ecef_mps = Eigen::Vector3d(1200, -2500, 900);
  m.sat_clock_drift_s_per_s = 1e-11;
  m.omega_body_radps = Eigen::Vector3d(0.01, -0.02, 0.3);
  m.doppler_hz = 1234.5;
  m.wavelength_m = 0.19;
  m.sigma_mps = 1.0;
  auto a = Pose(Eigen::Vector3d(1, 2, 3), 0.3), b = Pose(Eigen::Vector3d(2, 2.5, 3), 0.33);
  std::array<double, 9> sa{5, 1, 0, 0, 0, 0, 0, 0, 0}, sb{5.5, 1.2, 0.1, 0, 0, 0, 0, 0, 0};
  double drift = 12.0;
  std::unique_ptr<ceres::CostFunction> c(CreateDopplerFactor(m));
  const double err = test::MaxJacobianError(
      *c, {a.data(), b.data(), sa.data(), sb.data(), &drift},
      [&] { return DopplerResidual(m, a.data(), b.data(), sa.data(), sb.data(), drift); }, 1e-4);
  EXPECT_LT(err, 1e-5);
  // The one-state form (pose, speed_bias, drift): the residual at k = k+1.
  std::unique_ptr<ceres::CostFunction> one(CreateDopplerFactor(m, true));
  ASSERT_EQ(one->parameter_block_sizes().size(), 3u);
  const double* blocks[3] = {a.data(), sa.data(), &drift};
  double r = 0.0;
  ASSERT_TRUE(one->Evaluate(blocks, &r, nullptr));
  EXPECT_NEAR(r, DopplerResidual(m, a.data(), a.data(), sa.data(), sa.data(), drift), 1e-12);
  const double err1 = test::MaxJacobianError(
      *one, {a.data(), sa.data(), &drift},
      [&] { return DopplerResidual(m, a.data(), a.data(), sa.data(), sa.data(), drift); }, 1e-4);
  EXPECT_LT(err1, 1e-5);
}

TEST(MapOffset, GnssFactorsSeeTheMapPoseMovedByTheOffset) {
  // The GNSS factors with the map offset delta equal those without it at the pose moved by
  // delta (world = map + delta), for code and carrier, and their Jacobians match numbers.
  const double lambda = 0.190293672798365;
  const Eigen::Vector3d lever(0.3, -0.2, 1.2), delta(0.8, -1.5, 0.3);
  DdCodeMeasurement code = CodeAt(TestFrame().EnuToEcef(Eigen::Vector3d(3, 4, 5)), 0.4, lever);
  auto a = Pose(Eigen::Vector3d(10, 20, 1), 0.3, 0.05), b = Pose(Eigen::Vector3d(11, 21, 1), 0.35);
  auto a_w = a, b_w = b;
  for (int k = 0; k < 3; ++k) {
    a_w[k] += delta(k);
    b_w[k] += delta(k);
  }
  std::array<double, 3> d{delta.x(), delta.y(), delta.z()};
  EXPECT_NEAR(DdCodeResidual(code, a.data(), b.data(), d.data()),
              DdCodeResidual(code, a_w.data(), b_w.data()), 1e-9);
  EXPECT_GT(std::abs(DdCodeResidual(code, a.data(), b.data(), d.data()) -
                     DdCodeResidual(code, a.data(), b.data())), 0.1);
  std::unique_ptr<ceres::CostFunction> c(CreateDdCodeFactorWithOffset(code));
  EXPECT_LT(test::MaxJacobianError(*c, {a.data(), b.data(), d.data()},
                                   [&] { return DdCodeResidual(code, a.data(), b.data(), d.data()); },
                                   1e-3),
            1e-5);
  // The carrier: its ambiguity at the offset pose is that at the moved pose.
  const DdCarrierMeasurement m = CarrierOn(code, lambda, 1.0, 1234.56);
  double n = DdCarrierAmbiguityAt(m, a.data(), b.data(), d.data());
  EXPECT_NEAR(DdCarrierResidual(m, a.data(), b.data(), n, d.data()), 0.0, 1e-7);
  EXPECT_NEAR(n, DdCarrierAmbiguityAt(m, a_w.data(), b_w.data()), 1e-7);
  n += 0.3;
  std::unique_ptr<ceres::CostFunction> cc(CreateDdCarrierFactorWithOffset(m));
  EXPECT_LT(test::MaxJacobianError(
                *cc, {a.data(), b.data(), d.data(), &n},
                [&] { return DdCarrierResidual(m, a.data(), b.data(), n, d.data()); }, 1e-3),
            1e-5);
}

TEST(MapOffset, RandomWalkPriorAndStepSigma) {
  // Step sigma^2 = q_t^2 dt + q_d^2 d: 0.01 m/sqrt(s) over 0.1 s and 0.1 m/sqrt(m) over 0.7 m.
  EXPECT_NEAR(MapOffsetStepSigmaM(0.01, 0.1, 0.1, 0.7), std::sqrt(1e-5 + 7e-3), 1e-12);
  EXPECT_NEAR(MapOffsetStepSigmaM(0.0, 1.0, 0.1, 0.0), 1e-3, 1e-15);  // standing: the floor
  std::unique_ptr<ceres::CostFunction> rw(CreateMapOffsetRandomWalkFactor(Eigen::Vector3d::Constant(0.2)));
  std::array<double, 3> da{1.0, 2.0, 3.0}, db{1.1, 1.6, 3.0};
  double* blocks[2] = {da.data(), db.data()};
  std::array<double, 3> r{};
  ASSERT_TRUE(rw->Evaluate(blocks, r.data(), nullptr));
  EXPECT_NEAR(r[0], 0.5, 1e-12);
  EXPECT_NEAR(r[1], -2.0, 1e-12);
  EXPECT_NEAR(r[2], 0.0, 1e-12);
  std::unique_ptr<ceres::CostFunction> prior(
      CreateMapOffsetPriorFactor(Eigen::Vector3d(0.0, 0.0, 1.0), 0.1));
  double* one[1] = {da.data()};
  ASSERT_TRUE(prior->Evaluate(one, r.data(), nullptr));
  EXPECT_NEAR(r[0], 10.0, 1e-12);
  EXPECT_NEAR(r[1], 20.0, 1e-12);
  EXPECT_NEAR(r[2], 20.0, 1e-12);
}

TEST(MapOffset, DriftRateStepResidual) {
  // r = [(delta_b - delta_a - rho_a d) / sigma_step ; (rho_b - rho_a) / sigma_rate].
  std::unique_ptr<ceres::CostFunction> c(
      CreateMapOffsetDriftFactor(Eigen::Vector3d(0.1, 0.1, 0.05), 10.0, 0.001));
  std::array<double, 3> da{1.0, 2.0, 3.0}, ra{0.01, 0.0, 0.004}, db{1.1, 2.1, 3.04},
      rb{0.01, 0.002, 0.005};
  double* blocks[4] = {da.data(), ra.data(), db.data(), rb.data()};
  std::array<double, 6> r{};
  ASSERT_TRUE(c->Evaluate(blocks, r.data(), nullptr));
  EXPECT_NEAR(r[0], 0.0, 1e-12);               // 1.1 - 1.0 - 0.01 * 10
  EXPECT_NEAR(r[1], 1.0, 1e-12);               // 0.1 / 0.1
  EXPECT_NEAR(r[2], 0.0, 1e-12);               // 0.04 - 0.004 * 10
  EXPECT_NEAR(r[4], 2.0, 1e-12);               // 0.002 / 0.001
  EXPECT_NEAR(r[5], 1.0, 1e-12);
  EXPECT_NEAR(MapOffsetRateStepSigma(1.5e-4, 100.0), 1.5e-3, 1e-15);
  EXPECT_NEAR(MapOffsetRateStepSigma(1.5e-4, 0.0), 1e-6, 1e-18);  // standing: the floor
}

// A chain of 40 offsets 10 m apart; the first 20 see a position fix of a steady slope,
// 0.005 m per m (the LIO's vertical drift), the last 20 see nothing. With the drift rate the
// window carries the slope on through the gap; the random walk stops where the fixes stop.
TEST(MapOffset, DriftRateCarriesTheSlopeThroughAGap) {
  constexpr int kFrames = 40, kSeen = 20;
  constexpr double kStepM = 10.0, kSlope = 0.005;
  for (const bool rate : {true, false}) {
    std::vector<std::array<double, 3>> delta(kFrames), rho(kFrames);
    ceres::Problem problem;
    for (int k = 0; k < kFrames; ++k) {
      delta[k] = {0.0, 0.0, 0.0};
      rho[k] = {0.0, 0.0, 0.0};
      if (k < kSeen) {
        problem.AddResidualBlock(
            CreateMapOffsetPriorFactor(Eigen::Vector3d(0.0, 0.0, kSlope * kStepM * k), 0.02),
            nullptr, delta[k].data());
      }
      if (k == 0) {
        if (rate) problem.AddResidualBlock(CreateMapOffsetPriorFactor(Eigen::Vector3d::Zero(), 0.01), nullptr, rho[0].data());
        continue;
      }
      const Eigen::Vector3d sigma = Eigen::Vector3d::Constant(MapOffsetStepSigmaM(0.0, 1.0, 0.02, kStepM));
      if (rate) {
        problem.AddResidualBlock(
            CreateMapOffsetDriftFactor(sigma, kStepM, MapOffsetRateStepSigma(1.5e-4, kStepM)), nullptr,
            delta[k - 1].data(), rho[k - 1].data(), delta[k].data(), rho[k].data());
      } else {
        problem.AddResidualBlock(CreateMapOffsetRandomWalkFactor(sigma), nullptr,
                                 delta[k - 1].data(), delta[k].data());
      }
    }
    ceres::Solver::Options so;
    so.max_num_iterations = 20;
    ceres::Solver::Summary sum;
    ceres::Solve(so, &problem, &sum);
    const double truth_end = kSlope * kStepM * (kFrames - 1);  // 1.95 m
    if (rate) {
      EXPECT_NEAR(rho[kFrames - 1][2], kSlope, 2e-4);
      EXPECT_NEAR(delta[kFrames - 1][2], truth_end, 0.05);
    } else {  // stays at the last fix, 0.95 m, a metre short
      EXPECT_NEAR(delta[kFrames - 1][2], kSlope * kStepM * (kSeen - 1), 0.05);
    }
    EXPECT_NEAR(delta[kFrames - 1][0], 0.0, 1e-6);
  }
}

TEST(MapOffset, DriftRateInTheVehicleFrameTurnsWithTheYaw) {
  // Yaw 90 deg (body x to the north): a rate of (0.01 forward, 0.002 left, 0.004 up) over 10 m
  // steps the offset 0.1 m north, 0.02 m west, 0.04 m up.
  std::unique_ptr<ceres::CostFunction> c(CreateMapOffsetDriftFactor(
      Eigen::Vector3d(0.1, 0.1, 0.05), 10.0, 0.001, std::numbers::pi / 2));
  std::array<double, 3> da{1.0, 2.0, 3.0}, ra{0.01, 0.002, 0.004}, db{0.98, 2.1, 3.04}, rb = ra;
  double* blocks[4] = {da.data(), ra.data(), db.data(), rb.data()};
  std::array<double, 6> r{};
  ASSERT_TRUE(c->Evaluate(blocks, r.data(), nullptr));
  for (double x : r) EXPECT_NEAR(x, 0.0, 1e-12);
  const Eigen::Vector3d step = MapOffsetDriftStepEnu(ra.data(), 10.0, std::numbers::pi / 2);
  EXPECT_NEAR((step - Eigen::Vector3d(-0.02, 0.1, 0.04)).norm(), 0.0, 1e-12);
  const std::array<double, 7> north{0, 0, 0, 0, 0, std::sin(std::numbers::pi / 4), std::cos(std::numbers::pi / 4)};
  EXPECT_NEAR(HeadingYawRad(north.data()), std::numbers::pi / 2, 1e-12);
}

// A drive east for 20 steps of 10 m, then north for 20 with nothing seen: the LIO drifts
// 0.004 m per m to its left (a LiDAR mounted 0.23 deg off in yaw). The rate in the vehicle's
// frame turns with the car and carries the drift west after the corner; the ENU rate keeps
// pushing north and ends ~0.8 m off.
TEST(MapOffset, VehicleFrameRateCarriesASidewaysDriftRoundACorner) {
  constexpr int kFrames = 40, kSeen = 20;
  constexpr double kStepM = 10.0, kSide = 0.004;
  auto yaw_at = [](int k) { return k <= kSeen ? 0.0 : std::numbers::pi / 2; };  // step into k
  // Truth: east leg drifts north (left of east), north leg drifts west (left of north).
  std::vector<Eigen::Vector3d> truth(kFrames, Eigen::Vector3d::Zero());
  for (int k = 1; k < kFrames; ++k) {
    truth[k] = truth[k - 1] + (k <= kSeen ? Eigen::Vector3d(0, kSide * kStepM, 0)
                                          : Eigen::Vector3d(-kSide * kStepM, 0, 0));
  }
  for (const bool vehicle : {true, false}) {
    std::vector<std::array<double, 3>> delta(kFrames), rho(kFrames);
    ceres::Problem problem;
    for (int k = 0; k < kFrames; ++k) {
      delta[k] = {0.0, 0.0, 0.0};
      rho[k] = {0.0, 0.0, 0.0};
      if (k < kSeen) problem.AddResidualBlock(CreateMapOffsetPriorFactor(truth[k], 0.02), nullptr, delta[k].data());
      if (k == 0) {
        problem.AddResidualBlock(CreateMapOffsetPriorFactor(Eigen::Vector3d::Zero(), 0.01), nullptr, rho[0].data());
        continue;
      }
      const Eigen::Vector3d sigma = Eigen::Vector3d::Constant(MapOffsetStepSigmaM(0.0, 1.0, 0.02, kStepM));
      problem.AddResidualBlock(
          CreateMapOffsetDriftFactor(sigma, kStepM, MapOffsetRateStepSigma(1.5e-4, kStepM),
                                     vehicle ? yaw_at(k) : 0.0),
          nullptr, delta[k - 1].data(), rho[k - 1].data(), delta[k].data(), rho[k].data());
    }
    ceres::Solver::Options so;
    so.max_num_iterations = 20;
    ceres::Solver::Summary sum;
    ceres::Solve(so, &problem, &sum);
    const Eigen::Vector3d end(delta[kFrames - 1][0], delta[kFrames - 1][1], delta[kFrames - 1][2]);
    const double err = (end - truth[kFrames - 1]).norm();
    if (vehicle) {
      EXPECT_LT(err, 0.1) << end.transpose();
    } else {
      EXPECT_GT(err, 0.5) << end.transpose();
    }
  }
}

TEST(AmbiguityFactor, HoldPriorResidualAndJacobian) {
  std::unique_ptr<ceres::CostFunction> c(CreateAmbiguityHoldFactor(17.0, 0.02));
  double n = 17.01;
  double* blocks[1] = {&n};
  double r = 0.0, j = 0.0;
  double* jac[1] = {&j};
  ASSERT_TRUE(c->Evaluate(blocks, &r, jac));
  EXPECT_NEAR(r, 0.5, 1e-9);
  EXPECT_NEAR(j, 50.0, 1e-9);
}

TEST(AmbiguityFactor, ResidualAndJacobian) {
  std::unique_ptr<ceres::CostFunction> c(CreateAmbiguityFactor(0.05));
  double nt = 12.2, nt1 = 12.0;
  double* blocks[2] = {&nt, &nt1};
  double r = 0.0, j0 = 0.0, j1 = 0.0;
  double* jac[2] = {&j0, &j1};
  ASSERT_TRUE(c->Evaluate(blocks, &r, jac));
  EXPECT_NEAR(r, 0.2 / 0.05, 1e-12);
  const double err = test::MaxJacobianError(*c, {&nt, &nt1}, [&] { return (nt - nt1) / 0.05; });
  EXPECT_LT(err, 1e-6);
}

TEST(AmbiguityFactor, MasterChangeIsTheDifferenceOfTheOldMastersChains) {
  // SD ambiguities (cycles): s 5, old master m 2, new master w 9. N(s,m) = 3, N(w,m) = 7,
  // N(s,w) = -4 = N(s,m) - N(w,m); N(m,w) = -7 = -N(w,m).
  std::unique_ptr<ceres::CostFunction> c(CreateMasterChangeFactor(0.1, true));
  double n_sw = -4.0, n_sm = 3.0, n_wm = 7.0;
  double r = 1.0;
  double* blocks[3] = {&n_sw, &n_sm, &n_wm};
  ASSERT_TRUE(c->Evaluate(blocks, &r, nullptr));
  EXPECT_NEAR(r, 0.0, 1e-12);
  n_sw = -3.9;
  ASSERT_TRUE(c->Evaluate(blocks, &r, nullptr));
  EXPECT_NEAR(r, 1.0, 1e-9);
  EXPECT_LT(test::MaxJacobianError(*c, {&n_sw, &n_sm, &n_wm}, [&] { return (n_sw - n_sm + n_wm) / 0.1; }), 1e-6);
  std::unique_ptr<ceres::CostFunction> old_master(CreateMasterChangeFactor(0.1, false));
  double n_mw = -7.0;
  double* two[2] = {&n_mw, &n_wm};
  ASSERT_TRUE(old_master->Evaluate(two, &r, nullptr));
  EXPECT_NEAR(r, 0.0, 1e-12);
  EXPECT_LT(test::MaxJacobianError(*old_master, {&n_mw, &n_wm}, [&] { return (n_mw + n_wm) / 0.1; }), 1e-6);
}

TEST(VirtualSatelliteFactor, PointToPlaneClosedFormAndJacobian) {
  // Plane x + y = 10 (ENU), from three of its points.
  VirtualSatellite vs;
  ASSERT_TRUE(PlaneFromThreePoints(Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(0, 10, 0),
                                   Eigen::Vector3d(5, 5, 7), &vs));
  EXPECT_NEAR(std::abs(vs.n_enu.dot(Eigen::Vector3d(1, 1, 0).normalized())), 1.0, 1e-12);
  EXPECT_FALSE(PlaneFromThreePoints(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1),
                                    Eigen::Vector3d(2, 2, 2), &vs));
  ASSERT_TRUE(PlaneFromThreePoints(Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(0, 10, 0),
                                   Eigen::Vector3d(5, 5, 7), &vs));
  LidarToBody x;
  x.t_body_lidar_m = Eigen::Vector3d(0, 0, 1.5);
  x.q_body_lidar = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  // Body at (2, 3, 0) yaw 0.2; choose the LiDAR point whose ENU image is 0.3 m off the plane.
  const auto pose = Pose(Eigen::Vector3d(2, 3, 0), 0.2);
  const Eigen::Quaterniond q(pose[6], pose[3], pose[4], pose[5]);
  const Eigen::Vector3d target = Eigen::Vector3d(4, 6, 2) + 0.3 * vs.n_enu;  // 4 + 6 = 10
  vs.p_lidar_m = x.q_body_lidar.conjugate() * (q.conjugate() * (target - Eigen::Vector3d(2, 3, 0)) -
                                               x.t_body_lidar_m);
  const double w = 0.25, sigma = 0.1;
  EXPECT_NEAR(VirtualSatelliteResidual(vs, x, sigma, w, pose.data()), std::sqrt(w) * 0.3 / sigma,
              1e-9);
  auto p = pose;
  std::unique_ptr<ceres::CostFunction> c(CreateVirtualSatelliteFactor(vs, x, sigma, w));
  const double err = test::MaxJacobianError(
      *c, {p.data()}, [&] { return VirtualSatelliteResidual(vs, x, sigma, w, p.data()); }, 1e-5);
  EXPECT_LT(err, 1e-5);
}

TEST(VirtualSatelliteFactor, WorldVariantSeesThePoseMovedByTheOffset) {
  // Plane z = 0 (the ground); the feature 1.5 m below the LiDAR of a body at the origin.
  VirtualSatellite vs;
  vs.n_enu = Eigen::Vector3d::UnitZ();
  vs.p_a_enu_m = Eigen::Vector3d(3, -2, 0);
  LidarToBody x;
  x.t_body_lidar_m = Eigen::Vector3d(0.2, 0, 1.5);
  vs.p_lidar_m = Eigen::Vector3d(5, 1, -1.5);  // ENU image (5.2, 1, 0): on the plane
  const auto pose = Pose(Eigen::Vector3d(0, 0, 0), 0.0);
  const double w = 2.0, sigma = 0.05;
  EXPECT_NEAR(VirtualSatelliteResidual(vs, x, sigma, w, pose.data()), 0.0, 1e-12);
  // An offset along the normal moves the point off the plane by its length; one in the plane
  // does nothing. The map-pose factor ignores the offset.
  std::array<double, 3> delta{0.7, -0.4, 0.12};
  EXPECT_NEAR(VirtualSatelliteResidual(vs, x, sigma, w, pose.data(), delta.data()),
              std::sqrt(w) * 0.12 / sigma, 1e-9);
  std::unique_ptr<ceres::CostFunction> c(CreateWorldVirtualSatelliteFactor(vs, x, sigma, w));
  ASSERT_EQ(c->parameter_block_sizes().size(), 2u);
  EXPECT_EQ(c->parameter_block_sizes()[1], 3);
  auto p = Pose(Eigen::Vector3d(0.3, -0.2, 0.1), 0.2, 0.05);  // rotation Jacobian not trivial
  const double err = test::MaxJacobianError(
      *c, {p.data(), delta.data()},
      [&] { return VirtualSatelliteResidual(vs, x, sigma, w, p.data(), delta.data()); }, 1e-5);
  EXPECT_LT(err, 1e-5);
}

}  // namespace
}  // namespace canyon::tdla
