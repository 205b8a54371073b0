// The RTK filter pieces against closed forms, and the whole filter on noise-free synthetic
// observations made from real broadcast orbits (GSI navigation file): true position and true
// DD integers recovered; a cycle slip (LLI) re-fixed with the new integer.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "core/ephemeris/ephemeris_store.h"
#include "core/geodesy.h"
#include "core/rinex/rinex_nav.h"
#include "core/signals.h"
#include "estimator/rtk/kalman_update.h"
#include "estimator/rtk/range_model.h"
#include "estimator/rtk/sd_code_fde.h"
#include "estimator/rtk/sd_epoch.h"
#include "estimator/rtk/signal_plan.h"
#include "estimator/rtk/rtk_run.h"
#include "estimator/rtk/slip_detector.h"
#include "tests/util/test_data.h"

namespace canyon {
namespace {

TEST(KalmanUpdate, ScalarClosedForm) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(3, 3);
  x(1) = 2.0;
  P(1, 1) = 4.0;
  Eigen::MatrixXd H(1, 1);
  H << 1.0;
  Eigen::VectorXd v(1);
  v << 1.0;  // measured 3, predicted 2
  Eigen::MatrixXd R(1, 1);
  R << 1.0;
  ASSERT_TRUE(KalmanUpdate({1}, H, v, R, &x, &P).ok());
  EXPECT_NEAR(x(1), 2.0 + 4.0 / 5.0, 1e-12);
  EXPECT_NEAR(P(1, 1), 4.0 - 16.0 / 5.0, 1e-12);
  EXPECT_EQ(x(0), 0.0);
  R << -10.0;  // S not positive definite: refused, state untouched
  EXPECT_FALSE(KalmanUpdate({1}, H, v, R, &x, &P).ok());
  EXPECT_NEAR(x(1), 2.8, 1e-12);
}

SdObservation SlipObs(int prn, int f, double lam, double phase_r, double phase_b) {
  SdObservation o;
  o.sat = SatId{GnssSystem::kGps, prn};
  o.frequency = f;
  o.wavelength_m = lam;
  o.phase_rover_cycles = phase_r;
  o.phase_base_cycles = phase_b;
  return o;
}

TEST(SlipDetector, LliGeometryFreeAndDoppler) {
  RtkOptions opt;
  SlipDetector det(opt);
  const double l1 = 0.1903, l2 = 0.2442;
  std::vector<SdObservation> e0 = {SlipObs(1, 0, l1, 1000, 10), SlipObs(1, 1, l2, 800, 8)};
  auto r0 = det.Detect(GpsTime::FromWeekTow(2000, 0), e0);
  EXPECT_FALSE(r0.slip[0] || r0.slip[1]);
  // One cycle on L1 changes the SD geometry-free combination by 0.19 m > 0.05 m.
  std::vector<SdObservation> e1 = {SlipObs(1, 0, l1, 1001, 10), SlipObs(1, 1, l2, 800, 8)};
  auto r1 = det.Detect(GpsTime::FromWeekTow(2000, 1), e1);
  EXPECT_TRUE(r1.slip[0] && r1.slip[1]);
  EXPECT_EQ(r1.gf_slips, 1);
  // A common phase change on both frequencies scaled by wavelength (geometry) is no slip.
  std::vector<SdObservation> e2 = {SlipObs(1, 0, l1, 1001 + 10 / l1, 10), SlipObs(1, 1, l2, 800 + 10 / l2, 8)};
  EXPECT_FALSE(det.Detect(GpsTime::FromWeekTow(2000, 2), e2).slip[0]);
  // LLI bit 0 on the base.
  e2[0].lli_base = 1;
  EXPECT_TRUE(det.Detect(GpsTime::FromWeekTow(2000, 3), e2).slip[0]);

  // Single frequency: Doppler prediction, 4 satellites, one with a 20-cycle jump.
  SlipDetector dop(opt);
  std::vector<SdObservation> a, b;
  for (int prn = 1; prn <= 4; ++prn) {
    SdObservation o = SlipObs(prn, 0, l1, 5000.0 * prn, 100.0);
    o.doppler_rover_hz = -100.0 * prn;  // phase grows by 100*prn cycles per second
    o.doppler_base_hz = 0.0;
    a.push_back(o);
    o.phase_rover_cycles += 100.0 * prn + (prn == 3 ? 20.0 : 0.0);
    b.push_back(o);
  }
  dop.Detect(GpsTime::FromWeekTow(2000, 0), a);
  const SlipResult rb = dop.Detect(GpsTime::FromWeekTow(2000, 1), b);
  EXPECT_EQ(rb.doppler_slips, 1);
  EXPECT_TRUE(rb.slip[2]);
  EXPECT_FALSE(rb.slip[0] || rb.slip[1] || rb.slip[3]);
}

// Noise-free observations consistent with the filter's model, for a receiver at p. `nlos_m`:
// an excess path (m) added to the code and carrier of these PRNs (a reflection only).
ObsEpoch MakeEpoch(const EphemerisStore& eph, GpsTime t, const Eigen::Vector3d& p,
                   double clock_m, const std::map<int, std::array<int, 2>>& n,
                   const std::set<int>& lli, const std::map<int, double>& nlos_m = {}) {
  ObsEpoch e;
  e.time = t;
  const Geodetic g = EcefToGeodetic(p);
  (void)g;
  for (const SatId& sat : eph.Satellites()) {
    if (sat.system != GnssSystem::kGps) continue;
    double pr = 2.2e7;
    std::optional<SatState> st;
    for (int it = 0; it < 4; ++it) {
      st = eph.ComputeForPseudorange(sat, t, pr);
      if (!st) break;
      pr = ModelRange(*st, p, t).range_m + clock_m;
    }
    if (!st) continue;
    const RangeModel m = ModelRange(*st, p, t);
    if (m.elevation_rad < 10 * kDegToRad) continue;
    SatObservation so;
    so.sat = sat;
    const char bands[2] = {'1', '2'};
    for (int f = 0; f < 2; ++f) {
      SignalObservation s;
      s.signal = Signal{GnssSystem::kGps, bands[f], f == 0 ? 'C' : 'W'};
      const double lam = *WavelengthM(GnssSystem::kGps, bands[f]);
      auto extra = nlos_m.find(sat.prn);
      const double excess_m = extra == nlos_m.end() ? 0.0 : extra->second;
      s.pseudorange_m = m.range_m + clock_m + excess_m;
      auto it = n.find(sat.prn);
      const int amb = it == n.end() ? 0 : it->second[f];
      s.carrier_cycles = (m.range_m + clock_m + excess_m) / lam + amb;
      s.lli = lli.count(sat.prn) ? 1 : 0;
      so.signals.push_back(s);
    }
    e.sats.push_back(so);
  }
  return e;
}

TEST(RtkFilter, NoiseFreeSyntheticRecoversPositionAndIntegers) {
  const auto dir = test::DataPath("real/rtklib_gsi_0759_3040");
  CANYON_REQUIRE_DATA(dir);
  auto nav = ReadRinexNav((dir / "07590920.05n").string());
  ASSERT_TRUE(nav.ok());
  const EphemerisStore eph(*nav);
  const Eigen::Vector3d p_base(-3978241.958, 3382840.234, 3649900.853);
  const Eigen::Vector3d p_rover(-3976219.187, 3382371.604, 3652511.141);
  ObsData rover, base;
  std::map<int, std::array<int, 2>> n_rover, n_base;
  for (int prn = 1; prn <= 32; ++prn) {
    n_rover[prn] = {prn * 7 - 100, prn * 3 + 11};
    n_base[prn] = {-prn * 5, prn * 13 - 40};
  }
  const GpsTime t0 = GpsTime::FromWeekTow(1316, 518400.0);
  for (int k = 0; k < 20; ++k) {
    const GpsTime t = t0.PlusSeconds(30.0 * k);
    std::set<int> lli;
    if (k == 12) {  // a slip of +3 / +5 cycles on every satellite of the rover from epoch 12
      for (auto& [prn, v] : n_rover) v = {v[0] + 3, v[1] + 5};
      for (int prn = 1; prn <= 32; ++prn) lli.insert(prn);
    }
    rover.epochs.push_back(MakeEpoch(eph, t, p_rover, 1234.5 + k, n_rover, lli));
    base.epochs.push_back(MakeEpoch(eph, t, p_base, -77.0 * k, n_base, {}));
  }
  rover.header.obs_types['G'] = {"C1C", "L1C", "C2W", "L2W"};
  base.header.obs_types = rover.header.obs_types;
  RtkOptions opt;
  opt.use_glonass = opt.use_galileo = opt.use_beidou = opt.use_qzss = false;
  auto run = RunRtk(rover, base, eph, p_base, opt);
  ASSERT_TRUE(run.ok()) << run.error().ToString();
  ASSERT_EQ(run->epochs.size(), 20u);
  int checked = 0;
  for (const RtkEpochSolution& e : run->epochs) {
    ASSERT_EQ(e.quality, RtkQuality::kFix) << e.time.ToString();
    EXPECT_LT((e.p_ecef_m - p_rover).norm(), 1e-3) << e.time.ToString();
    for (const RtkSatRecord& r : e.sats) {
      for (int f = 0; f < 2; ++f) {
        if (!r.fixed_ambiguity[f] || !r.master[f] || *r.master[f] == r.sat) continue;
        const int s = r.sat.prn, w = r.master[f]->prn;
        const int64_t want = (n_rover[s][f] - n_base[s][f]) - (n_rover[w][f] - n_base[w][f]);
        EXPECT_EQ(*r.fixed_ambiguity[f], want) << e.time.ToString() << " " << r.sat.ToString();
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(RtkRun, RejectsBadBaseAndNoCommonEpochs) {
  ObsData rover, base;
  ObsEpoch e;
  e.time = GpsTime::FromWeekTow(2000, 10.0);
  rover.epochs.push_back(e);
  e.time = GpsTime::FromWeekTow(2000, 500.0);
  base.epochs.push_back(e);
  const EphemerisStore eph;
  RtkOptions opt;
  auto r = RunRtk(rover, base, eph, Eigen::Vector3d(-3978241.958, 3382840.234, 3649900.853), opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no common epochs"), std::string::npos);
  EXPECT_EQ(r.error().ExitCode(), 2);
  r = RunRtk(rover, base, eph, Eigen::Vector3d(NAN, 0, 0), opt);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().ExitCode(), 2);
  opt.ratio_threshold = 0.5;
  r = RunRtk(rover, base, eph, Eigen::Vector3d(-3978241.958, 3382840.234, 3649900.853), opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("ratio_threshold"), std::string::npos);
}

// A reflected-only (NLOS) satellite: its code and carrier are 25 m long on every frequency.
// The SD code FDE must find it, also when it is the highest satellite (the DD master, which a
// test on DD rows could not single out), and the RTK with the FDE then fixes at the true
// position; without it, the float solution carries the excess path.
class RtkNlos : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = test::DataPath("real/rtklib_gsi_0759_3040");
    CANYON_REQUIRE_DATA(dir);
    auto nav = ReadRinexNav((dir / "07590920.05n").string());
    ASSERT_TRUE(nav.ok());
    eph_ = EphemerisStore(*nav);
    for (int prn = 1; prn <= 32; ++prn) {
      n_rover_[prn] = {prn * 7 - 100, prn * 3 + 11};
      n_base_[prn] = {-prn * 5, prn * 13 - 40};
    }
    // The satellites in view at t0 by elevation at the rover (highest first).
    const ObsEpoch e = MakeEpoch(eph_, t0_, p_rover_, 0.0, n_rover_, {});
    std::vector<std::pair<double, int>> el;
    for (const SatObservation& so : e.sats) {
      const auto st = eph_.ComputeForPseudorange(so.sat, t0_, so.signals[0].pseudorange_m);
      el.push_back({ModelRange(*st, p_rover_, t0_).elevation_rad, so.sat.prn});
    }
    std::sort(el.rbegin(), el.rend());
    for (const auto& [elev, prn] : el) by_elevation_.push_back(prn);
  }
  // 20 epochs, 30 s apart, with the NLOS satellites given.
  RtkRunResult Run(const std::map<int, double>& nlos, bool fde) {
    ObsData rover, base;
    for (int k = 0; k < 20; ++k) {
      const GpsTime t = t0_.PlusSeconds(30.0 * k);
      rover.epochs.push_back(MakeEpoch(eph_, t, p_rover_, 1234.5 + k, n_rover_, {}, nlos));
      base.epochs.push_back(MakeEpoch(eph_, t, p_base_, -77.0 * k, n_base_, {}));
    }
    rover.header.obs_types['G'] = {"C1C", "L1C", "C2W", "L2W"};
    base.header.obs_types = rover.header.obs_types;
    RtkOptions opt;
    opt.use_glonass = opt.use_galileo = opt.use_beidou = opt.use_qzss = false;
    opt.code_fde.enabled = fde;
    auto run = RunRtk(rover, base, eph_, p_base_, opt);
    EXPECT_TRUE(run.ok());
    return run.ok() ? *run : RtkRunResult{};
  }
  EphemerisStore eph_;
  std::map<int, std::array<int, 2>> n_rover_, n_base_;
  std::vector<int> by_elevation_;
  const GpsTime t0_ = GpsTime::FromWeekTow(1316, 518400.0);
  const Eigen::Vector3d p_base_{-3978241.958, 3382840.234, 3649900.853};
  const Eigen::Vector3d p_rover_{-3976219.187, 3382371.604, 3652511.141};
};

TEST_F(RtkNlos, SdCodeFdeExcludesTheReflectedSatelliteEvenAsMaster) {
  ASSERT_GE(by_elevation_.size(), 7u);
  for (const int bad : {by_elevation_[0], by_elevation_[3]}) {
    const ObsEpoch rover = MakeEpoch(eph_, t0_, p_rover_, 99.0, n_rover_, {}, {{bad, 25.0}});
    const ObsEpoch base = MakeEpoch(eph_, t0_, p_base_, 7.0, n_base_, {});
    std::map<SatId, SatState> rs, bs;
    for (const SatObservation& so : rover.sats) {
      rs[so.sat] = *eph_.ComputeForPseudorange(so.sat, t0_, so.signals[0].pseudorange_m);
    }
    for (const SatObservation& so : base.sats) {
      bs[so.sat] = *eph_.ComputeForPseudorange(so.sat, t0_, so.signals[0].pseudorange_m);
    }
    RtkOptions opt;
    opt.use_glonass = opt.use_galileo = opt.use_beidou = opt.use_qzss = false;
    ObsData hdr;
    hdr.header.obs_types['G'] = {"C1C", "L1C", "C2W", "L2W"};
    const SignalPlan plan(hdr.header, hdr.header);
    SdEpoch e = BuildSdEpoch(rover, base, rs, bs, p_base_, plan, opt);
    const SdCodeFdeResult r = SdCodeFde(p_base_, opt, &e);
    ASSERT_TRUE(r.valid);
    EXPECT_TRUE(r.chi2_passed);
    EXPECT_EQ(r.num_excluded_sats, 1) << "bad G" << bad;
    for (size_t i = 0; i < e.obs.size(); ++i) {
      EXPECT_EQ(r.excluded[i], e.obs[i].sat.prn == bad) << e.obs[i].sat.ToString();
    }
    EXPECT_LT((r.p_ecef_m - p_rover_).norm(), 1e-3);
    // Clean epoch: nothing excluded.
    const ObsEpoch clean = MakeEpoch(eph_, t0_, p_rover_, 99.0, n_rover_, {});
    SdEpoch c = BuildSdEpoch(clean, base, rs, bs, p_base_, plan, opt);
    const SdCodeFdeResult rc = SdCodeFde(p_base_, opt, &c);
    EXPECT_TRUE(rc.valid && rc.chi2_passed);
    EXPECT_EQ(rc.num_excluded_sats, 0);
  }
}

TEST_F(RtkNlos, FilterWithCodeFdeFixesAtTheTruthWithoutItDoesNot) {
  ASSERT_GE(by_elevation_.size(), 7u);
  const std::map<int, double> nlos = {{by_elevation_[2], 25.0}};
  const RtkRunResult with = Run(nlos, true);
  const RtkRunResult without = Run(nlos, false);
  ASSERT_EQ(with.epochs.size(), 20u);
  ASSERT_EQ(without.epochs.size(), 20u);
  double worst_with = 0.0, mean_without = 0.0;
  for (size_t k = 0; k < 20; ++k) {
    EXPECT_EQ(with.epochs[k].code_excluded, 1);
    worst_with = std::max(worst_with, (with.epochs[k].p_ecef_m - p_rover_).norm());
    mean_without += (without.epochs[k].p_ecef_m - p_rover_).norm() / 20.0;
    EXPECT_EQ(with.epochs[k].quality, RtkQuality::kFix);
  }
  EXPECT_LT(worst_with, 1e-3);
  EXPECT_GT(mean_without, 0.5);  // the 25 m excess path leaks into the float solution
}

}  // namespace
}  // namespace canyon
