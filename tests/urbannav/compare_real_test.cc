// `canyon compare-real` on a short urban_canyon_1 simulation beside the real 2021 TST M8T file:
// the table is recomputed here from the RINEX files by an independent count (tracked
// satellites per analysed epoch, LLI slips, epochs), and C/N0 rises with elevation.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "core/rinex/rinex_obs.h"
#include "core/staged_output.h"
#include "tools/compare_real.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> Csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> r;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) r.push_back(c);
    rows.push_back(r);
  }
  return rows;
}

// Tracked satellites (with a pseudorange) at the first epoch of every GPS second.
std::vector<int> TrackedAt1Hz(const ObsData& obs) {
  std::vector<int> out;
  int64_t last = -1;
  for (const ObsEpoch& e : obs.epochs) {
    const int64_t s = (e.time.ns() + 500000) / 1000000000;
    if (s == last) continue;
    last = s;
    int n = 0;
    for (const SatObservation& sat : e.sats) {
      bool code = false;
      for (const SignalObservation& o : sat.signals) code = code || o.has_code();
      n += code;
    }
    out.push_back(n);
  }
  return out;
}

int LliSlips(const ObsData& obs) {
  int n = 0;
  for (const ObsEpoch& e : obs.epochs) {
    for (const SatObservation& sat : e.sats) {
      for (const SignalObservation& o : sat.signals) n += o.has_carrier() && (o.lli & 1);
    }
  }
  return n;
}

namespace tools_arcs {
std::vector<double> Sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace tools_arcs

TEST(CompareReal, ShortSimulationBesideTheRealM8t) {
  const fs::path real_dir = DataPath("real/urbannav_hk_2021_rinex_glio");
  CANYON_REQUIRE_DATA(real_dir);
  CANYON_REQUIRE_DATA(DataPath("real/urbannav_hk_groundtruth_calib"));
  const fs::path dir = TempDir("compare_real");
  const fs::path sim = dir / "sim";
  const CommandResult s = RunCanyon("simulate " + (SourceRoot() / "scenes/data/urban_canyon_1.yaml").string() +
                                    " --duration 20 --no-lidar -o " + sim.string());
  ASSERT_EQ(s.status, 0) << s.output;
  const fs::path real = real_dir / "20210517.light-urban.tste.ublox.m8t.GC.obs";
  const fs::path out = dir / "cmp";
  const CommandResult r = RunCanyon(
      "compare-real --sim " + sim.string() + " --real " + real.string() + " --nav " +
      (real_dir / "hksc137c.nav").string() + " --truth " +
      DataPath("real/urbannav_hk_groundtruth_calib/UrbanNav_TST_GT_raw.txt").string() + " -o " +
      out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"compare.md", "compare.csv", "cn0_elevation.csv", "epochs.csv"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  if (RunShell("/usr/bin/python3 -c 'import matplotlib, numpy'").status == 0) {
    EXPECT_TRUE(fs::exists(out / "compare.png")) << r.output;
  }
  auto sim_obs = ReadRinexObs((sim / "gnss/rover.obs").string());
  auto real_obs = ReadRinexObs(real.string());
  ASSERT_TRUE(sim_obs.ok() && real_obs.ok());
  const std::map<std::string, std::vector<int>> want = {{"sim", TrackedAt1Hz(*sim_obs)},
                                                        {"real", TrackedAt1Hz(*real_obs)}};
  std::map<std::string, std::vector<int>> got;
  for (const auto& row : Csv(out / "epochs.csv")) {
    if (row.size() < 3 || row[0] == "receiver") continue;
    got[row[0]].push_back(std::stoi(row[2]));
  }
  EXPECT_EQ(got["sim"], want.at("sim"));
  EXPECT_EQ(got["real"], want.at("real"));
  EXPECT_EQ(want.at("sim").size(), 21u);  // 20 s at 10 Hz analysed at 1 Hz, both ends
  // The summary table agrees with the same counts.
  std::map<std::string, std::pair<double, double>> table;
  for (const auto& row : Csv(out / "compare.csv")) {
    if (row.size() != 4 || row[0] == "metric") continue;
    auto num = [](const std::string& x) { return x == "-" ? NAN : std::stod(x); };
    table[row[0] + "/" + row[1]] = {num(row[2]), num(row[3])};
  }
  EXPECT_EQ(table["epochs_analysed/"].first, 21);
  EXPECT_EQ(table["epochs_analysed/"].second, static_cast<double>(want.at("real").size()));
  EXPECT_EQ(table["lli_slips/"].first, LliSlips(*sim_obs));
  EXPECT_EQ(table["lli_slips/"].second, LliSlips(*real_obs));
  double mean_real = 0;
  for (int n : want.at("real")) mean_real += n;
  mean_real /= static_cast<double>(want.at("real").size());
  EXPECT_NEAR(table["tracked_mean/all"].second, mean_real, 1e-4);
  // C/N0 rises with elevation: the highest populated bin beats the lowest, sim and real.
  const auto bins = Csv(out / "cn0_elevation.csv");
  for (int col : {5, 10}) {  // sim_p50, real_p50
    double low = NAN, high = NAN;
    for (size_t i = 1; i < bins.size(); ++i) {
      if (bins[i][static_cast<size_t>(col - 3)] == "0" || bins[i][col] == "-") continue;
      if (std::isnan(low)) low = std::stod(bins[i][col]);
      high = std::stod(bins[i][col]);
    }
    EXPECT_GT(high, low + 3.0) << "column " << col;
  }
  const std::string md = *ReadFile(out / "compare.md");
  EXPECT_NE(md.find("## What differs"), std::string::npos);
  EXPECT_NE(md.find("| cn0_mean_dbhz | 30-40 |"), std::string::npos);
  // Carrier arcs: the table's share of carrier time in arcs of >= 10 s lies in [0, 1] and the
  // mean arc of 20 s of simulation is at most the 20 s run.
  EXPECT_GE(table["carrier_time_in_arcs/>=10s"].second, 0.0);
  EXPECT_LE(table["carrier_time_in_arcs/>=10s"].second, 1.0);
  EXPECT_GT(table["carrier_arc_mean_s/"].first, 0.0);
  EXPECT_LE(table["carrier_arc_mean_s/"].first, 20.1);
}

// Carrier arcs on a hand-made 1 Hz file, lengths worked out by hand: G01 slips (LLI) at t = 5,
// G02 is gone for t = 3-5 and comes back without LLI, C07 has a code but no carrier.
TEST(CompareReal, CarrierArcsEndAtLliAndAtGapsLongerThanTheLimit) {
  ObsData obs;
  const SatId g01{GnssSystem::kGps, 1}, g02{GnssSystem::kGps, 2}, c07{GnssSystem::kBeidou, 7};
  for (int k = 0; k < 10; ++k) {
    ObsEpoch e;
    e.time = GpsTime::FromWeekTow(2158, 1000.0 + k);
    auto add = [&](SatId sat, bool carrier, bool lli) {
      SatObservation s;
      s.sat = sat;
      SignalObservation o;
      o.pseudorange_m = 2.2e7;
      if (carrier) o.carrier_cycles = 1.1e8 + k;
      o.lli = lli ? 1 : 0;
      s.signals.push_back(o);
      e.sats.push_back(s);
    };
    add(g01, true, k == 5);
    if (k < 3 || k > 5) add(g02, true, false);
    add(c07, false, false);
    obs.epochs.push_back(e);
  }
  // 1.5 s limit: G01 0-4 and 5-9 (5 s each), G02 0-2 (3 s) and 6-9 (4 s).
  std::vector<double> a = tools_arcs::Sorted(cli::CarrierArcsS(obs, 1.5));
  EXPECT_EQ(a, (std::vector<double>{3.0, 4.0, 5.0, 5.0}));
  // A 4 s limit bridges G02's 4 s gap (t = 2 to 6): one arc of 10 s; G01 still ends at its LLI.
  a = tools_arcs::Sorted(cli::CarrierArcsS(obs, 4.0));
  EXPECT_EQ(a, (std::vector<double>{5.0, 5.0, 10.0}));
}

TEST(CompareReal, MissingInputsExitTwo) {
  const fs::path dir = TempDir("compare_real_bad");
  const CommandResult r = RunCanyon("compare-real --sim " + (dir / "none").string() +
                                    " --real x.obs --nav y.nav -o " + (dir / "o").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("rover.obs"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace canyon::test
