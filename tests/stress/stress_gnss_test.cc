// Each GNSS stress family shows its effect in the truth record of a short simulation
// (generated with `canyon stress --duration D --synthetic-ephemeris`, run with `canyon
// simulate --no-lidar`): NLOS share with H/W, foliage with canopy density, blockage with buses,
// slips in the storm window, multipath error with intensity, no BeiDou/Galileo and fewer
// satellites without them, 1 ms clock steps in the clock truth and the pseudoranges.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/rinex/rinex_obs.h"
#include "tests/stress/stress_test_util.h"

namespace canyon::test {
namespace {

namespace fs = std::filesystem;

// Generates `family` with `values`, simulates the members `labels`; returns their truth tables.
std::vector<fs::path> RunMembers(const std::string& test, const std::string& family,
                                 double duration_s, const std::string& values,
                                 const std::vector<std::string>& labels) {
  const fs::path dir = TempDir(test);
  const CommandResult g = GenerateFamily(dir / "scenes", family, duration_s, values);
  EXPECT_EQ(g.status, 0) << g.output;
  std::vector<fs::path> out;
  for (const std::string& l : labels) {
    const fs::path ds = dir / ("ds_" + l);
    const CommandResult s = SimulateScene(StressFile(dir / "scenes", family, l), ds);
    EXPECT_EQ(s.status, 0) << s.output;
    out.push_back(ds);
  }
  return out;
}

TEST(StressGnss, NlosShareRisesWithHeightToWidth) {
  const auto ds = RunMembers("stress_hw", "hw_ratio", 12, "0.5,2,6", {"hw_0p5", "hw_2", "hw_6"});
  // Among tracked signals the NLOS share rises up to H/W 2; in the deepest canyon reflections
  // are blocked too (measured: 0.43 at H/W 2, 0.39 at H/W 6), so beyond that it is the share of
  // all signals with no direct path (nlos + blocked) that keeps rising.
  double prev_nlos = -1, prev_open = 2, prev_no_direct = -1;
  size_t member = 0;
  for (const fs::path& d : ds) {
    int n = 0;
    const auto all = ClassShares(ReadCsv(d / "truth/gnss.csv"), false);
    const auto tracked = ClassShares(ReadCsv(d / "truth/gnss.csv"), true, &n);
    const double nlos = tracked.count("nlos") ? tracked.at("nlos") : 0.0;
    const double open = all.count("los") ? all.at("los") : 0.0;
    std::cout << d.filename() << ": " << n << " tracked, nlos share " << nlos << ", los share of all "
              << open << "\n";
    ASSERT_GT(n, 100);
    const double no_direct = (all.count("nlos") ? all.at("nlos") : 0.0) +
                             (all.count("blocked") ? all.at("blocked") : 0.0);
    if (member++ < 2) {
      EXPECT_GT(nlos, prev_nlos) << d;  // NLOS among the tracked signals rises
    }
    EXPECT_GT(no_direct, prev_no_direct) << d;
    prev_no_direct = no_direct;
    EXPECT_LT(open, prev_open) << d;   // clear line of sight falls
    prev_nlos = nlos;
    prev_open = open;
  }
  EXPECT_GT(prev_nlos, 0.2);  // H/W = 6: a deep canyon
}

TEST(StressGnss, FoliageShareRisesWithCanopyDensity) {
  const auto ds = RunMembers("stress_trees", "tree_canopy", 12, "0,0.5,1", {"trees_0", "trees_0p5", "trees_1"});
  double prev = -1;
  for (const fs::path& d : ds) {
    const auto all = ClassShares(ReadCsv(d / "truth/gnss.csv"), false);
    const double foliage = all.count("foliage") ? all.at("foliage") : 0.0;
    std::cout << d.filename() << ": foliage share " << foliage << "\n";
    if (prev < 0) {
      EXPECT_EQ(foliage, 0.0);  // no trees, no foliage
    }
    EXPECT_GT(foliage, prev);
    prev = foliage;
  }
}

TEST(StressGnss, BusesBlockSignals) {
  const auto ds = RunMembers("stress_bus", "bus_blockage", 15, "0,16", {"buses_0", "buses_16"});
  std::vector<double> share;
  for (const fs::path& d : ds) {
    const auto all = ClassShares(ReadCsv(d / "truth/gnss.csv"), false);
    double s = 0;
    for (const char* c : {"blocked", "nlos"}) s += all.count(c) ? all.at(c) : 0.0;
    std::cout << d.filename() << ": blocked + nlos share " << s << "\n";
    share.push_back(s);
  }
  EXPECT_LT(share[0], 0.02);  // open road: only the ground
  EXPECT_GT(share[1], share[0] + 0.01);
}

// Slips per minute per tracked signal inside [5, 15) s of a 20 s drive.
struct SlipCount {
  double before = 0, inside = 0, signal_minutes_inside = 0;
};

SlipCount CountSlips(const CsvTable& t) {
  SlipCount c;
  const double t0 = t.Num(0, "tow");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.At(r, "tracked") != "1") continue;
    const double s = t.Num(r, "tow") - t0;
    const bool slip = t.At(r, "slip") == "1";
    if (s < 5.0 - 1e-6) c.before += slip;
    if (s >= 5.0 - 1e-6 && s < 15.0 - 1e-6) {
      c.inside += slip;
      c.signal_minutes_inside += 0.1 / 60.0;
    }
  }
  return c;
}

TEST(StressGnss, SlipStormRaisesSlipsPerMinuteInItsWindow) {
  const auto ds = RunMembers("stress_storm", "slip_storm", 20, "0,60", {"rate_0", "rate_60"});
  const SlipCount base = CountSlips(ReadCsv(ds[0] / "truth/gnss.csv"));
  const SlipCount storm = CountSlips(ReadCsv(ds[1] / "truth/gnss.csv"));
  const double base_rate = base.inside / base.signal_minutes_inside;
  const double storm_rate = storm.inside / storm.signal_minutes_inside;
  std::cout << "slips per minute per signal in the window: baseline " << base_rate << ", storm "
            << storm_rate << " (" << storm.inside << " slips in " << storm.signal_minutes_inside
            << " signal-minutes)\n";
  // Before the storm the runs are identical (same seeds, no extra draws).
  EXPECT_EQ(base.before, storm.before);
  // Poisson: the storm adds 60 per minute per signal (1 - exp(-0.1) per epoch ~ 57.1 / min);
  // the count must lie within 5 sigma of baseline + storm.
  const double expected = base.inside + storm.signal_minutes_inside * 600.0 * (1 - std::exp(-0.1));
  EXPECT_NEAR(storm.inside, expected, 5.0 * std::sqrt(expected));
  EXPECT_GT(storm_rate, base_rate + 40.0);
}

TEST(StressGnss, MultipathErrorRisesWithIntensity) {
  const auto ds = RunMembers("stress_mp", "multipath", 12, "0,1", {"mp_0", "mp_1"});
  std::vector<double> mean_abs;
  for (const fs::path& d : ds) {
    const CsvTable t = ReadCsv(d / "truth/gnss.csv");
    double sum = 0;
    int n = 0;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      if (t.At(r, "tracked") != "1") continue;
      sum += std::abs(t.Num(r, "code_mp_m")) + t.Num(r, "excess_delay_m");
      ++n;
    }
    ASSERT_GT(n, 100);
    mean_abs.push_back(sum / n);
    std::cout << d.filename() << ": mean |code multipath| + NLOS delay of tracked signals "
              << sum / n << " m\n";
  }
  EXPECT_GT(mean_abs[1], 1.2 * mean_abs[0]);
}

TEST(StressGnss, ConstellationLossKeepsGpsOnlyAndFewSatellites) {
  const auto ds = RunMembers("stress_const", "constellation_loss", 10, "0,35", {"mask_0", "mask_35"});
  std::vector<double> sats_per_epoch;
  for (const fs::path& d : ds) {
    const CsvTable t = ReadCsv(d / "truth/gnss.csv");
    std::set<std::string> systems;
    double min_el = 90;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      systems.insert(t.At(r, "sat").substr(0, 1));
      min_el = std::min(min_el, t.Num(r, "el_deg"));
    }
    EXPECT_EQ(systems, std::set<std::string>{"G"}) << d;
    auto obs = ReadRinexObs((d / "gnss/rover.obs").string());
    ASSERT_TRUE(obs.ok()) << obs.error().ToString();
    double n = 0;
    for (const ObsEpoch& e : obs->epochs) {
      for (const SatObservation& s : e.sats) EXPECT_EQ(s.sat.system, GnssSystem::kGps);
      n += static_cast<double>(e.sats.size());
    }
    sats_per_epoch.push_back(n / static_cast<double>(obs->epochs.size()));
    std::cout << d.filename() << ": " << sats_per_epoch.back() << " satellites per epoch, lowest "
              << min_el << " deg\n";
    if (d.filename() == "ds_mask_35") {
      EXPECT_GE(min_el, 35.0);
    }
  }
  EXPECT_LT(sats_per_epoch[1], sats_per_epoch[0]);
  EXPECT_LE(sats_per_epoch[1], 6.0);  // few satellites
}

TEST(StressGnss, ClockJumpsShowInClockTruthAndPseudoranges) {
  const auto ds = RunMembers("stress_clock", "clock_jumps", 12, "0,5", {"every_0", "every_5"});
  // Truth: jump_s = 1 ms exactly at 5 s and 10 s, nowhere else; none without jumps.
  const CsvTable none = ReadCsv(ds[0] / "truth/rcv_clock.csv");
  const CsvTable jumps = ReadCsv(ds[1] / "truth/rcv_clock.csv");
  ASSERT_EQ(jumps.rows.size(), 121u);
  ASSERT_EQ(none.rows.size(), 121u);
  std::vector<double> jump_times;
  for (size_t r = 0; r < jumps.rows.size(); ++r) {
    EXPECT_EQ(none.Num(r, "jump_s"), 0.0);
    if (jumps.Num(r, "jump_s") != 0.0) {
      EXPECT_DOUBLE_EQ(jumps.Num(r, "jump_s"), 1e-3);
      jump_times.push_back(jumps.Num(r, "tow") - jumps.Num(0, "tow"));
      // The bias steps by the jump (plus under a microsecond of drift over 0.1 s).
      EXPECT_NEAR(jumps.Num(r, "bias_s") - jumps.Num(r - 1, "bias_s"), 1e-3, 1e-6);
    }
  }
  ASSERT_EQ(jump_times.size(), 2u);
  EXPECT_NEAR(jump_times[0], 5.0, 1e-6);
  EXPECT_NEAR(jump_times[1], 10.0, 1e-6);
  // Observations: every pseudorange jumps by c x 1 ms between the epochs at 4.9 s and 5.0 s
  // (second difference against the epoch before removes the range change).
  auto obs = ReadRinexObs((ds[1] / "gnss/rover.obs").string());
  ASSERT_TRUE(obs.ok()) << obs.error().ToString();
  auto code = [&](int k, const SatId& sat, double* p) {
    for (const SatObservation& s : obs->epochs[k].sats) {
      if (s.sat == sat && !s.signals.empty() && s.signals[0].has_code()) {
        *p = s.signals[0].pseudorange_m;
        return true;
      }
    }
    return false;
  };
  // Median over the satellites (an NLOS switch can move one pseudorange by tens of metres).
  auto median_second_difference = [&](int k) {
    std::vector<double> d;
    for (const SatObservation& s : obs->epochs[k].sats) {
      double p0, p1, p2;
      if (code(k - 2, s.sat, &p0) && code(k - 1, s.sat, &p1) && code(k, s.sat, &p2)) {
        d.push_back((p2 - p1) - (p1 - p0));
      }
    }
    EXPECT_GE(d.size(), 4u) << "epoch " << k;
    if (d.empty()) return 0.0;
    std::sort(d.begin(), d.end());
    return d[d.size() / 2];
  };
  EXPECT_NEAR(median_second_difference(50), 299792.458, 30.0);   // 5.0 s: the jump
  EXPECT_NEAR(median_second_difference(100), 299792.458, 30.0);  // 10.0 s
  EXPECT_NEAR(median_second_difference(30), 0.0, 30.0);          // 3.0 s: none
}

}  // namespace
}  // namespace canyon::test
