// `canyon oracle` on 20 s of simulated urban_canyon_2 (GNSS only), checked against the
// truth by an independent reading of truth/gnss.csv and both RINEX files: no NLOS signal is
// left, exactly the NLOS ones are gone, the line-of-sight codes lost exactly their truth
// code_mp_m, the rest of the dataset is linked; a dataset without truth exits 2 and writes
// nothing.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#include "core/rinex/rinex_obs.h"
#include "core/staged_output.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon::test {
namespace {

namespace fs = std::filesystem;

struct Row {
  std::string cls;
  double code_mp_m = 0;
};
// (tow in 0.1 s, satellite "G05", band digit)
using Key = std::tuple<long, std::string, char>;

std::map<Key, Row> ReadTruthRows(const fs::path& csv) {
  std::map<Key, Row> out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // week,tow,sat,signal,class,excess_delay_m,code_mp_m,...
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) c.push_back(f);
    out[{std::lround(std::stod(c[1]) * 10), c[2], c[3][0]}] = {c[4], std::stod(c[6])};
  }
  return out;
}

TEST(Oracle, DropsNlosAndCleansLineOfSightCodes) {
  const fs::path dir = TempDir("oracle");
  const fs::path data = dir / "data";
  const CommandResult s = RunCanyon("simulate " + (SourceRoot() / "scenes/data/urban_canyon_2.yaml").string() +
                                    " --duration 20 --no-lidar -o " + data.string());
  ASSERT_EQ(s.status, 0) << s.output;
  const fs::path out = dir / "oracle";
  const CommandResult r = RunCanyon("oracle " + data.string() + " -o " + out.string() + " --clean-codes");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::map<Key, Row> truth = ReadTruthRows(data / "truth/gnss.csv");
  auto in = ReadRinexObs((data / "gnss/rover.obs").string());
  auto edited = ReadRinexObs((out / "gnss/rover.obs").string());
  ASSERT_TRUE(in.ok() && edited.ok());
  ASSERT_EQ(in->epochs.size(), edited->epochs.size());
  int nlos_in = 0, los_checked = 0;
  for (size_t k = 0; k < in->epochs.size(); ++k) {
    const long tow10 = std::lround(in->epochs[k].time.tow_s() * 10);
    std::map<std::pair<std::string, char>, double> code_out;
    for (const SatObservation& so : edited->epochs[k].sats) {
      for (const SignalObservation& sg : so.signals) {
        const Key key{tow10, so.sat.ToString(), sg.signal.band};
        ASSERT_TRUE(truth.count(key)) << so.sat.ToString() << " at " << tow10;
        EXPECT_NE(truth.at(key).cls, "nlos") << so.sat.ToString() << " at " << tow10;
        code_out[{so.sat.ToString(), sg.signal.band}] = sg.pseudorange_m;
      }
    }
    for (const SatObservation& so : in->epochs[k].sats) {
      for (const SignalObservation& sg : so.signals) {
        const Row& t = truth.at({tow10, so.sat.ToString(), sg.signal.band});
        auto it = code_out.find({so.sat.ToString(), sg.signal.band});
        if (t.cls == "nlos") {
          ++nlos_in;
          EXPECT_EQ(it, code_out.end());
          continue;
        }
        ASSERT_NE(it, code_out.end());
        const double want = t.cls == "los" || t.cls == "multipath" ? sg.pseudorange_m - t.code_mp_m
                                                                  : sg.pseudorange_m;
        EXPECT_NEAR(it->second, want, 1.5e-3);  // RINEX keeps millimetres
        los_checked += (t.cls == "los" || t.cls == "multipath") && std::abs(t.code_mp_m) > 0.01;
      }
    }
  }
  EXPECT_GT(nlos_in, 100);      // urban_canyon_2: NLOS in every second
  EXPECT_GT(los_checked, 50);  // and reflections on line-of-sight signals (94 in 20 s)
  // The rest of the dataset is the source's, linked.
  EXPECT_TRUE(fs::is_symlink(out / "meta.json"));
  EXPECT_TRUE(fs::is_symlink(out / "gnss/base.obs"));
  EXPECT_EQ(*ReadFile(out / "truth/gnss.csv"), *ReadFile(data / "truth/gnss.csv"));
  const std::string report = *ReadFile(out / "oracle.json");
  EXPECT_NE(report.find("\"nlos_dropped\": " + std::to_string(nlos_in)), std::string::npos) << report;
  // Into the dataset itself: exit 2, nothing written there.
  const CommandResult inside = RunCanyon("oracle " + data.string() + " -o " + (data / "o").string());
  EXPECT_EQ(inside.status, 2) << inside.output;
  EXPECT_FALSE(fs::exists(data / "o"));
  // Without the truth: exit 2, naming the file, and no output folder.
  fs::remove(data / "truth/gnss.csv");
  const fs::path none = dir / "none";
  const CommandResult bad = RunCanyon("oracle " + data.string() + " -o " + none.string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("truth/gnss.csv"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(none));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace canyon::test
