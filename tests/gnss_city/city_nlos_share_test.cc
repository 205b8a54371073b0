// Urban canyon 1, 120 s: the share of NLOS among the received rover signals must be 15-60 %
// (the paper saw about a third of the satellites NLOS in urban canyon 1). Received = the signal
// has a pseudorange in gnss/rover.obs, i.e. truth `tracked` = 1 (checked row by row): the
// receiver's code loop tracks down to 12 dB-Hz, its carrier loop (truth column `carrier`) only
// above 22-28 dB-Hz, so most NLOS signals of a real low-cost receiver are code-only
// (docs/physics.md "Receiver"). The share among carrier-tracked signals is printed beside it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "core/rinex/rinex_obs.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon::test {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

TEST(CityTruth, UrbanCanyon1NlosShareOfTrackedSignals) {
  CANYON_REQUIRE_DATA(DataPath("real/urbannav_hk_2021_rinex_glio/hksc137c.nav"));
  const auto dir = TempDir("city_nlos_share");
  const auto ds = dir / "ds";
  const CommandResult sim = RunCanyon("simulate " +
                                      (SourceRoot() / "scenes/data/urban_canyon_1.yaml").string() +
                                      " -o " + ds.string() + " --duration 120 --no-lidar");
  ASSERT_EQ(sim.status, 0) << sim.output;
  // Signals with a pseudorange in the rover RINEX, keyed by (epoch ns, satellite, signal).
  auto obs = ReadRinexObs((ds / "gnss/rover.obs").string());
  ASSERT_TRUE(obs.ok()) << obs.error().ToString();
  std::set<std::tuple<int64_t, std::string, std::string>> received;
  for (const ObsEpoch& e : obs->epochs) {
    for (const SatObservation& so : e.sats) {
      for (const SignalObservation& o : so.signals) {
        if (std::isnan(o.pseudorange_m)) continue;
        received.insert({e.time.ns(), so.sat.ToString(), o.signal.Code()});
      }
    }
  }
  ASSERT_GT(received.size(), 1000u);
  std::ifstream in(ds / "truth/gnss.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = Split(line);
  int week = -1, tow = -1, sat = -1, sig = -1, cls = -1, tracked = -1, carrier = -1;
  for (size_t i = 0; i < header.size(); ++i) {
    const int c = static_cast<int>(i);
    if (header[i] == "week") week = c;
    if (header[i] == "tow") tow = c;
    if (header[i] == "sat") sat = c;
    if (header[i] == "signal") sig = c;
    if (header[i] == "class") cls = c;
    if (header[i] == "tracked") tracked = c;
    if (header[i] == "carrier") carrier = c;
  }
  ASSERT_TRUE(week >= 0 && tow >= 0 && sat >= 0 && sig >= 0 && cls >= 0 && tracked >= 0 &&
              carrier >= 0);
  std::map<std::string, int> counts, carrier_counts;
  int n_received = 0, n_carrier = 0, n_carrier_not_received = 0, n_tracked_mismatch = 0;
  while (std::getline(in, line)) {
    const auto f = Split(line);
    if (f.size() != header.size()) continue;
    const int64_t t_ns = GpsTime::FromWeekTow(std::stoi(f[week]), std::stod(f[tow])).ns();
    const bool is_received = received.count({t_ns, f[sat], f[sig]}) > 0;
    if ((f[tracked] == "1") != is_received) ++n_tracked_mismatch;
    if (f[carrier] == "1") {
      ++n_carrier;
      ++carrier_counts[f[cls]];
      if (!is_received) ++n_carrier_not_received;
    }
    if (!is_received) continue;
    ++n_received;
    ++counts[f[cls]];
  }
  // Every pseudorange in the RINEX has its truth row, and carrier tracking implies code tracking.
  EXPECT_EQ(static_cast<size_t>(n_received), received.size());
  EXPECT_EQ(n_carrier_not_received, 0);
  EXPECT_EQ(n_tracked_mismatch, 0);  // tracked = 1 exactly when the RINEX has the pseudorange
  EXPECT_EQ(counts["blocked"], 0);
  const double share = static_cast<double>(counts["nlos"]) / n_received;
  const double carrier_share = static_cast<double>(carrier_counts["nlos"]) / std::max(n_carrier, 1);
  std::cout << "urban_canyon_1, 120 s: " << n_received << " received rover signals: nlos "
            << counts["nlos"] << " (" << 100 * share << " %), multipath " << counts["multipath"]
            << ", los " << counts["los"] << ", foliage " << counts["foliage"] << "; "
            << n_carrier << " carrier-tracked (carrier = 1): nlos " << carrier_counts["nlos"]
            << " (" << 100 * carrier_share << " %)\n";
  EXPECT_GE(share, 0.15);
  EXPECT_LE(share, 0.60);
  // Every class the city can produce appears.
  EXPECT_GT(counts["multipath"], 0);
  EXPECT_GT(counts["los"], 0);
}

}  // namespace
}  // namespace canyon::test
