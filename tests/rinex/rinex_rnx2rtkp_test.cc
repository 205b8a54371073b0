// Files we write are readable by RTKLIB: Debian's rnx2rtkp gives the same single-point
// solutions from our RINEX 3.04 copies as from the original files. Skipped when rnx2rtkp is not
// installed.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/rinex/rinex_nav.h"
#include "core/rinex/rinex_obs.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon {
namespace {

constexpr const char* kRnx2rtkp = "/usr/bin/rnx2rtkp";

// Solution lines of a .pos file (header lines start with '%').
std::vector<std::string> Solutions(const std::filesystem::path& pos) {
  std::ifstream in(pos);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '%') out.push_back(line);
  }
  return out;
}

std::vector<std::string> RunSpp(const std::filesystem::path& dir, const std::string& tag,
                                const std::string& sys, const std::vector<std::string>& files) {
  const auto pos = dir / (tag + ".pos");
  // Appended piece by piece: GCC 12 reports a false -Warray-bounds on the chained operator+
  // (GCC bug 105329).
  std::string cmd = kRnx2rtkp;
  cmd += " -p 0 -sys ";
  cmd += sys;
  cmd += " -o ";
  cmd += pos.string();
  for (const std::string& f : files) cmd += " " + f;
  const test::CommandResult r = test::RunShell(cmd + " 2>/dev/null");
  EXPECT_EQ(r.status, 0) << cmd << "\n" << r.output;
  return Solutions(pos);
}

void CheckSameSolutions(const std::string& name, const std::string& sys,
                        const std::vector<std::string>& obs_nav, size_t min_solutions) {
  if (!std::filesystem::exists(kRnx2rtkp)) GTEST_SKIP() << "rnx2rtkp not installed";
  const auto dir = test::TempDir("rnx2rtkp_" + name);
  std::vector<std::string> originals, ours;
  for (size_t i = 0; i < obs_nav.size(); ++i) {
    const auto p = test::DataPath("real/" + obs_nav[i]);
    CANYON_REQUIRE_DATA(p);
    originals.push_back(p.string());
    const auto out = dir / ("ours" + std::to_string(i) + (i == 0 ? ".obs" : ".nav"));
    if (i == 0) {
      Result<ObsData> d = ReadRinexObs(p.string());
      ASSERT_TRUE(d.ok()) << d.error().ToString();
      ASSERT_TRUE(WriteRinexObs304(*d, out.string()).ok());
    } else {
      Result<NavData> d = ReadRinexNav(p.string());
      ASSERT_TRUE(d.ok()) << d.error().ToString();
      ASSERT_TRUE(WriteRinexNav304(*d, out.string()).ok());
    }
    ours.push_back(out.string());
  }
  const std::vector<std::string> a = RunSpp(dir, "original", sys, originals);
  const std::vector<std::string> b = RunSpp(dir, "ours", sys, ours);
  EXPECT_GE(a.size(), min_solutions);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "solution " << i;
}

TEST(RinexRnx2rtkp, GsiRinex2CopyGivesSameSolutions) {
  // RTKLIB solves 115 of the 120 epochs (README: the last five fail its GDOP test).
  CheckSameSolutions("gsi", "G",
                     {"rtklib_gsi_0759_3040/07590920.05o", "rtklib_gsi_0759_3040/07590920.05n"}, 115);
}

TEST(RinexRnx2rtkp, UrbanNav2019GpsBeidouCopyGivesSameSolutions) {
  CheckSameSolutions("urbannav2019", "G,C",
                     {"urbannav_hk_tst_20190428_rover_only/COM3_190428_124409.obs",
                      "urbannav_hk_tst_20190428_rover_only/hksc1180.19n",
                      "urbannav_hk_tst_20190428_rover_only/hksc1180.19b"},
                     500);
}

TEST(RinexRnx2rtkp, UrbanNav2021MixedNavCopyGivesSameSolutions) {
  CheckSameSolutions("urbannav2021", "G,R,E,C",
                     {"urbannav_hk_2021_rinex_glio/20210517.light-urban.tste.ublox.f9p.obs",
                      "urbannav_hk_2021_rinex_glio/hksc137c.nav"},
                     250);
}

}  // namespace
}  // namespace canyon
