// Double differences: covariance against D Sigma D^T, master choice, the bracketed residual
// against a closed form, the Jacobian against numeric differentiation, the weighting formula.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "estimator/dd/dd_carrier.h"
#include "estimator/dd/dd_covariance.h"
#include "estimator/dd/dd_pseudorange.h"
#include "estimator/dd/dd_weighting.h"
#include "estimator/dd/master_selection.h"

namespace canyon {
namespace {

constexpr double kDegToRadTest = 3.14159265358979323846 / 180.0;

SdObservation Obs(GnssSystem sys, int prn, int freq, double el_deg) {
  SdObservation o;
  o.sat = SatId{sys, prn};
  o.frequency = freq;
  o.elevation_rad = el_deg * kDegToRadTest;
  return o;
}

TEST(DdCovariance, EqualsDSigmaDt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  const int n = 7;
  std::vector<double> var(n);
  for (double& v : var) v = u(rng);
  // Two masters: 0 for obs 1..3, 4 for obs 5..6.
  const std::vector<DdPair> pairs = {{1, 0}, {2, 0}, {3, 0}, {5, 4}, {6, 4}};
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(pairs.size(), n);
  for (size_t k = 0; k < pairs.size(); ++k) {
    D(k, pairs[k].sat) = 1.0;
    D(k, pairs[k].master) = -1.0;
  }
  const Eigen::MatrixXd want = D * Eigen::VectorXd::Map(var.data(), n).asDiagonal() * D.transpose();
  const Eigen::MatrixXd got = DdCovariance(pairs, var);
  EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(got(0, 1), var[0]);  // correlated through the master
  EXPECT_DOUBLE_EQ(got(0, 3), 0.0);     // different masters
}

TEST(MasterSelection, HighestElevationPerSystemAndFrequency) {
  std::vector<SdObservation> obs = {
      Obs(GnssSystem::kGps, 1, 0, 30), Obs(GnssSystem::kGps, 2, 0, 70),
      Obs(GnssSystem::kGps, 3, 0, 50), Obs(GnssSystem::kBeidou, 6, 0, 20),
      Obs(GnssSystem::kBeidou, 7, 0, 80), Obs(GnssSystem::kGps, 1, 1, 30),
      Obs(GnssSystem::kGps, 3, 1, 50), Obs(GnssSystem::kQzss, 1, 0, 85)};
  std::vector<bool> usable(obs.size(), true);
  usable[1] = false;  // G02 L1 unusable: G03 becomes the GPS L1 master
  auto pairs = FormDdPairs(obs, usable, /*qzss_with_gps=*/false);
  auto master = MasterOf(pairs, static_cast<int>(obs.size()));
  EXPECT_EQ(master[0], 2);
  EXPECT_EQ(master[2], 2);
  EXPECT_EQ(master[3], 4);
  EXPECT_EQ(master[5], 6);
  EXPECT_EQ(master[7], -1);  // QZSS alone in its group
  EXPECT_EQ(pairs.size(), 3u);
  // With QZSS in the GPS group, J01 (85 deg) is the master of GPS L1.
  pairs = FormDdPairs(obs, usable, true);
  master = MasterOf(pairs, static_cast<int>(obs.size()));
  EXPECT_EQ(master[0], 7);
  EXPECT_EQ(master[2], 7);
}

TEST(MasterSelection, StickyMasterStaysUntilLost) {
  std::vector<SdObservation> obs = {Obs(GnssSystem::kGps, 1, 0, 30), Obs(GnssSystem::kGps, 2, 0, 70),
                                    Obs(GnssSystem::kGps, 3, 0, 50), Obs(GnssSystem::kBeidou, 6, 0, 20),
                                    Obs(GnssSystem::kBeidou, 7, 0, 80)};
  std::vector<bool> usable(obs.size(), true), preferred(obs.size(), false);
  preferred[2] = true;  // G03 was the GPS master: it stays, G02 is only 20 deg higher
  preferred[3] = true;  // C06 (20 deg) loses to C07 (80 deg): more than 25 deg higher
  auto master = MasterOf(FormDdPairs(obs, usable, false, preferred, 25 * kDegToRadTest), static_cast<int>(obs.size()));
  EXPECT_EQ(master[0], 2);
  EXPECT_EQ(master[1], 2);
  EXPECT_EQ(master[3], 4);
  usable[2] = false;  // the sticky master lost: the highest usable one takes over
  master = MasterOf(FormDdPairs(obs, usable, false, preferred, 25 * kDegToRadTest), static_cast<int>(obs.size()));
  EXPECT_EQ(master[0], 1);
  EXPECT_EQ(master[2], -1);
  // No preference: the plain rule.
  master = MasterOf(FormDdPairs(obs, std::vector<bool>(obs.size(), true), false, {}, 25 * kDegToRadTest),
                    static_cast<int>(obs.size()));
  EXPECT_EQ(master[0], 1);
  EXPECT_EQ(master[3], 4);
}

TEST(DdResidual, BracketedGeometryClosedForm) {
  SdObservation s, w;
  s.range_rover_m = 21e6 + 10.0;
  s.range_base_m = 21e6 + 3.0;
  w.range_rover_m = 20e6 + 7.0;
  w.range_base_m = 20e6 + 1.0;
  // Observations = model + clocks + a known DD offset of 0.25 m on s.
  const double clk_r = 123.0, clk_b = -45.0;
  s.code_rover_m = s.range_rover_m + clk_r + 0.25;
  s.code_base_m = s.range_base_m + clk_b;
  w.code_rover_m = w.range_rover_m + clk_r;
  w.code_base_m = w.range_base_m + clk_b;
  EXPECT_NEAR(DdPseudorangeResidual(s, w), 0.25, 1e-6);
  // The unbracketed form of the paper's (9) would add the master's SD range instead.
  const double rho_dd = (s.code_rover_m - s.code_base_m) - (w.code_rover_m - w.code_base_m);
  const double unbracketed = rho_dd - (s.range_rover_m - s.range_base_m) - w.range_rover_m +
                             w.range_base_m;  // = rho_dd - (r^s_SD) - r^w_SD
  EXPECT_NE(std::round(unbracketed * 1e3), std::round(0.25 * 1e3));
  // Carrier with integers: phi = (range + clk)/lambda + N.
  const double lam = 0.19;
  s.wavelength_m = w.wavelength_m = lam;
  const int n_rs = 17, n_bs = -4, n_rw = 9, n_bw = 30;
  s.phase_rover_cycles = (s.range_rover_m + clk_r) / lam + n_rs;
  s.phase_base_cycles = (s.range_base_m + clk_b) / lam + n_bs;
  w.phase_rover_cycles = (w.range_rover_m + clk_r) / lam + n_rw;
  w.phase_base_cycles = (w.range_base_m + clk_b) / lam + n_bw;
  EXPECT_NEAR(DdCarrierAmbiguityCycles(s, w), (n_rs - n_bs) - (n_rw - n_bw), 1e-6);
  EXPECT_NEAR(DdCarrierResidual(s, w, n_rs - n_bs + 5.0, n_rw - n_bw + 5.0), 0.0, 1e-6);
}

TEST(DdResidual, JacobianMatchesNumericDerivative) {
  const Eigen::Vector3d sat_s(15e6, 10e6, 18e6), sat_w(-5e6, 20e6, 15e6);
  const Eigen::Vector3d p(-3.97e6, 3.38e6, 3.65e6);
  auto model = [&](const Eigen::Vector3d& q) {
    return (sat_s - q).norm() - (sat_w - q).norm();
  };
  SdObservation s, w;
  s.los_rover_ecef = (sat_s - p).normalized();
  w.los_rover_ecef = (sat_w - p).normalized();
  const Eigen::RowVector3d J = DdGeometryJacobian(s, w);
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(i) = 1.0;  // central difference: truncation ~ d^2 / range, rounding ~ 1e-8 / d
    const double num = (model(p + d) - model(p - d)) / 2.0;
    EXPECT_NEAR(J(i), num, 1e-7);
  }
}

TEST(DdWeighting, RtklibErrorModel) {
  DdWeightOptions o;
  const double el = 30.0 * kDegToRadTest;
  const double phase = 2.0 * (0.003 * 0.003 + 0.003 * 0.003 / (0.25));
  EXPECT_NEAR(SdVarianceM2(o, GnssSystem::kGps, el, DdObservable::kCarrier, 0), phase, 1e-15);
  EXPECT_NEAR(SdVarianceM2(o, GnssSystem::kGps, el, DdObservable::kCode, 0), 1e4 * phase, 1e-10);
  EXPECT_NEAR(SdVarianceM2(o, GnssSystem::kGlonass, el, DdObservable::kCarrier, 1),
              1.5 * 1.5 * phase, 1e-15);
  std::string why;
  o.code_to_phase_ratio[1] = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace canyon
