// Triple-difference cycle-slip detection on a LIO-quality predicted state: injected slips of 1
// and 5 cycles are found at their epoch and satellite, nothing on clean data.
#include <cmath>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "estimator/tdla/td_slip_detector.h"
#include "estimator/tdla/tdla_window.h"
#include "tests/tdla/tdla_test_util.h"

namespace canyon::tdla {
namespace {

constexpr double kLambda = 0.19029367279836487;

struct Scenario {
  std::vector<Eigen::Vector3d> sats;
  std::vector<double> ambiguity;
};

Scenario Sky() {
  Scenario s;
  const double az[8] = {10, 55, 100, 150, 200, 250, 300, 340};
  const double el[8] = {80, 25, 40, 60, 35, 20, 50, 30};
  for (int i = 0; i < 8; ++i) {
    s.sats.push_back(test::SatelliteEcef(az[i], el[i]));
    s.ambiguity.push_back(1000.0 * i - 3333.0);
  }
  return s;
}

// Runs 30 epochs at 10 Hz with the given slips (epoch, satellite, cycles) and returns the
// flagged (epoch, satellite) pairs.
// `velocity_error_enu_mps`: the prediction runs off at this rate (a LIO in a degenerate street);
// `with_los`: the signals carry their line of sight (the displacement fit can run).
std::vector<std::pair<int, int>> RunEpochs(const std::vector<std::tuple<int, int, double>>& slips,
                                     double predict_sigma_m, std::vector<bool>* lli_epoch = nullptr,
                                     const Eigen::Vector3d& velocity_error_enu_mps = Eigen::Vector3d::Zero(),
                                     bool with_los = false, const TdSlipOptions& options = {}) {
  const Scenario sky = Sky();
  const LocalFrame f = test::TestFrame();
  const Eigen::Vector3d base = test::BaseEcef();
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  TdSlipDetector det(options);
  std::vector<double> amb = sky.ambiguity;
  std::vector<std::pair<int, int>> flagged;
  for (int k = 0; k < 30; ++k) {
    const GpsTime t = GpsTime::FromWeekTow(2200, 1000.0 + 0.1 * k);
    const Eigen::Vector3d r_enu(1.0 * k, 0.2 * k, 0.0);
    const Eigen::Vector3d r = f.EnuToEcef(r_enu);
    const Eigen::Vector3d r_pred =
        f.EnuToEcef(r_enu + 0.1 * k * velocity_error_enu_mps +
                    predict_sigma_m * Eigen::Vector3d(g(rng), g(rng), g(rng)));
    const double clock_m = 300.0 * k + 5.0 * std::sin(k);  // rover minus base clock, in m
    for (const auto& [e, s, c] : slips) {
      if (e == k) amb[s] += c;
    }
    std::vector<TdSignal> sig;
    for (int i = 0; i < 8; ++i) {
      const double sd_true = (sky.sats[i] - r).norm() - (sky.sats[i] - base).norm();
      TdSignal x;
      x.key = i;
      x.wavelength_m = kLambda;
      x.sd_phase_cycles = (sd_true + clock_m) / kLambda + amb[i] + 0.01 * g(rng);
      x.sd_range_m = (sky.sats[i] - r_pred).norm() - (sky.sats[i] - base).norm();
      x.lli_slip = lli_epoch != nullptr && (*lli_epoch)[k] && i == 0;
      if (with_los) x.los_unit = (sky.sats[i] - r_pred).normalized();
      sig.push_back(x);
    }
    const TdSlipResult res = det.Detect(t, sig);
    for (int i = 0; i < 8; ++i) {
      if (res.slip[i]) flagged.emplace_back(k, i);
    }
  }
  return flagged;
}

TEST(TdSlipDetector, NoSlipOnCleanData) {
  EXPECT_TRUE(RunEpochs({}, 0.01).empty());
}

TEST(TdSlipDetector, FindsOneAndFiveCycleSlips) {
  const auto f = RunEpochs({{5, 3, 1.0}, {8, 6, -5.0}, {12, 1, 1.0}}, 0.01);
  const std::vector<std::pair<int, int>> want = {{5, 3}, {8, 6}, {12, 1}};
  EXPECT_EQ(f, want);
}

TEST(TdSlipDetector, SlipOnTheHighestSatelliteFlagsOnlyIt) {
  // Satellite 0 (80 deg) would be the DD master: a master-referenced TD flags every DD.
  const auto f = RunEpochs({{9, 0, 1.0}}, 0.01);
  EXPECT_EQ(f, (std::vector<std::pair<int, int>>{{9, 0}}));
}

TEST(TdSlipDetector, CodeQualityPredictionCannotSeeOneCycle) {
  // With a 1 m predicted position (a code solution) the clean data already raise flags: the
  // method needs the LIO's prediction.
  EXPECT_FALSE(RunEpochs({}, 1.0).empty());
}

TEST(TdSlipDetector, DisplacementFitAbsorbsAWrongPredictedVelocity) {
  // The prediction runs 1.5 m/s off along the road (0.15 m = 0.8 cycles between epochs): the
  // median alone flags the clean signals; the clock + displacement fit flags exactly the slips.
  const Eigen::Vector3d dv(1.2, -0.9, 0.2);
  const std::vector<std::tuple<int, int, double>> slips = {{5, 3, 1.0}, {8, 6, -5.0}, {12, 1, 1.0}};
  const std::vector<std::pair<int, int>> want = {{5, 3}, {8, 6}, {12, 1}};
  TdSlipOptions no_fit;
  no_fit.fit_min_signals = 0;
  EXPECT_GT(RunEpochs({}, 0.01, nullptr, dv, true, no_fit).size(), 20u);
  EXPECT_TRUE(RunEpochs({}, 0.01, nullptr, dv, true).empty());
  EXPECT_EQ(RunEpochs(slips, 0.01, nullptr, dv, true), want);
  // Two slips in one epoch (7 of 8 signals left after the first is dropped): both found.
  EXPECT_EQ(RunEpochs({{6, 2, 1.0}, {6, 5, -1.0}}, 0.01, nullptr, dv, true),
            (std::vector<std::pair<int, int>>{{6, 2}, {6, 5}}));
  // A good prediction: the prior keeps dx near 0 and the result is the median test's.
  EXPECT_EQ(RunEpochs(slips, 0.01, nullptr, Eigen::Vector3d::Zero(), true), want);
}

TEST(TdSlipDetector, LliPassesThroughAndFewSatellitesAreUndetermined) {
  std::vector<bool> lli(30, false);
  lli[4] = true;
  const auto f = RunEpochs({}, 0.01, &lli);
  EXPECT_EQ(f, (std::vector<std::pair<int, int>>{{4, 0}}));

  TdSlipDetector det(TdSlipOptions{});
  std::vector<TdSignal> two = {{1, 10.0, kLambda, 0.0, false}, {2, 20.0, kLambda, 0.0, false}};
  const GpsTime t0 = GpsTime::FromWeekTow(2200, 0.0);
  det.Detect(t0, two);
  two[0].sd_phase_cycles += 3.0;
  const TdSlipResult r = det.Detect(t0.PlusSeconds(0.1), two);
  EXPECT_TRUE(r.undetermined[0]);
  EXPECT_FALSE(r.td_slip[0]);
  // Across a gap longer than max_gap_s: undetermined.
  std::vector<TdSignal> four;
  for (int i = 0; i < 4; ++i) four.push_back({i, 5.0 * i, kLambda, 0.0, false});
  det.Detect(t0.PlusSeconds(0.2), four);
  const TdSlipResult g = det.Detect(t0.PlusSeconds(5.0), four);
  EXPECT_TRUE(g.undetermined[0]);
}

// Where the triple difference above is undetermined (two signals), the link gate still judges
// the one pair: metres along the line of sight against 0.5 m + 1 m/s * gap.
TEST(CarriedAmbiguityJumps, GateGrowsWithTheGap) {
  const double gate_m = TdlaWindowOptions{}.link_jump_gate_m;
  const double gate_mps = TdlaWindowOptions{}.link_jump_gate_mps;
  ASSERT_DOUBLE_EQ(gate_m, 0.5);
  ASSERT_DOUBLE_EQ(gate_mps, 1.0);
  // urban_canyon_2 seed 1, t = 378.1 s: 49.7 cycles at L1 after 2.0 s (9.46 m against 2.5 m).
  EXPECT_TRUE(CarriedAmbiguityJumps(-49.7, kLambda, 2.0, gate_m, gate_mps));
  // 3 cycles (0.57 m) at the next epoch: beyond 0.6 m? No. 4 cycles (0.76 m): yes.
  EXPECT_FALSE(CarriedAmbiguityJumps(3.0, kLambda, 0.1, gate_m, gate_mps));
  EXPECT_TRUE(CarriedAmbiguityJumps(-4.0, kLambda, 0.1, gate_m, gate_mps));
  // The same 4 cycles after 1 s: within what the prediction may drift (1.5 m).
  EXPECT_FALSE(CarriedAmbiguityJumps(4.0, kLambda, 1.0, gate_m, gate_mps));
}

}  // namespace
}  // namespace canyon::tdla
