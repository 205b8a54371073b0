// Issue #11's goal runs (validation, long: about an hour of CPU): simulated urban_canyon_1 and
// urban_canyon_2, 10 minutes each; rtk and 3dla-ne on 3 seeds, lio, lc, 3dla, 3dla-cl on the
// first; prints the comparison table (canyon evaluate --table) and checks the goals: 3dla-ne
// fix rate >= 2.25x rtk's and >= rtk + 15 points, wrong fixes <= 1 % of fixed epochs, 3D mean
// error <= 0.5 m, availability 100 %, NLOS precision and recall >= 0.9 (uc1) / 0.8 (uc2), the
// same fix-rate goals against RTKLIB (rnx2rtkp, when installed), fix rate rtk < 3dla < 3dla-ne
// and 3dla-cl < 3dla-ne, 3D error 3dla-ne < lc, lio; Table 2 (3D error 60-keyframe map <
// 20-keyframe < drifted) and Fig. 11 (ADOP falling with --vs-weight 0, 1, 2.5 over 60 s).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon::tdla {
namespace {

namespace fs = std::filesystem;

nlohmann::json Metrics(const fs::path& run) {
  std::ifstream in(run / "metrics.json");
  return nlohmann::json::parse(in, nullptr, false);
}

double Num(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return -1.0;
  return j[key].get<double>();
}

void RunScene(const std::string& scene, double nlos_goal) {
  const fs::path root = fs::temp_directory_path() / ("canyon_tdla_validation_" + scene + "_" +
                                                     std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string yaml = (test::SourceRoot() / "scenes/data" / (scene + ".yaml")).string();
  std::map<std::string, std::vector<nlohmann::json>> m;
  for (int seed = 1; seed <= 3; ++seed) {
    const fs::path d = root / ("seed" + std::to_string(seed));
    auto sim = test::RunCanyon("simulate " + yaml + " --duration 600 --seed " + std::to_string(seed) +
                               " -o " + d.string());
    ASSERT_EQ(sim.status, 0) << sim.output;
    // `canyon estimate -m METHOD ARGS` into runs/NAME, evaluated; its metrics under m[NAME].
    auto run = [&](const std::string& name, const std::string& method, const std::string& args) {
      const fs::path out = d / "runs" / name;
      auto r = test::RunCanyon("estimate " + d.string() + " -m " + method + args + " -o " + out.string());
      ASSERT_EQ(r.status, 0) << name << ": " << r.output;
      auto e = test::RunCanyon("evaluate " + out.string() + " --truth " + d.string());
      ASSERT_EQ(e.status, 0) << e.output;
      m[name].push_back(Metrics(out));
    };
    std::vector<std::string> methods = {"rtk", "3dla-ne"};
    if (seed == 1) {
      for (const char* x : {"lio", "lc", "3dla", "3dla-cl"}) methods.push_back(x);
    }
    for (const std::string& method : methods) {
      run(method, method, "");
      if (::testing::Test::HasFatalFailure()) return;
    }
    // RTKLIB on the same RINEX, every seed (fix rate over all rover epochs).
    std::string rtklib;
    const fs::path conf = test::DataRoot() / "rtklib" / "sim_l1.conf";
    if (test::RunShell("command -v rnx2rtkp").status == 0 && fs::exists(conf)) {
      const fs::path pos = d / "runs" / "rtklib.pos";
      test::RunShell("rnx2rtkp -k " + conf.string() + " -o " + pos.string() + " " +
                     (d / "gnss/rover.obs").string() + " " + (d / "gnss/base.obs").string() + " " +
                     (d / "gnss/nav.rnx").string());
      const fs::path out = d / "runs" / "rtklib";
      auto e = test::RunCanyon("evaluate --solution " + pos.string() + " --truth " + d.string() +
                               " -o " + out.string());
      if (e.status == 0) {
        m["rtklib"].push_back(Metrics(out));
        rtklib = " --rtklib " + pos.string();
      }
    }
    if (seed == 1) {
      std::string runs;
      for (const char* x : {"rtk", "lio", "lc", "3dla", "3dla-ne", "3dla-cl"}) {
        runs += " " + (d / "runs" / x).string();
      }
      auto t = test::RunCanyon("evaluate --table" + runs + " --truth " + d.string() + rtklib);
      std::cout << scene << " (seed 1):\n" << t.output << "\n";
      // Table 2 (NLOS map) and Fig. 11 (ADOP against the VS weight, first 60 s).
      for (const auto& [name, args] : std::vector<std::pair<std::string, std::string>>{
               {"pcm20", " --pcm-window 20"}, {"drifted", " --nlos-map drifted"},
               {"vs0", " --vs-weight 0 --lio-max-duration 60"},
               {"vs1", " --vs-weight 1 --lio-max-duration 60"},
               {"vs2.5", " --vs-weight 2.5 --lio-max-duration 60"}}) {
        run(name, "3dla-ne", args);
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
  for (size_t k = 0; k < m["3dla-ne"].size(); ++k) {
    const auto& ne = m["3dla-ne"][k];
    const auto& rtk = m["rtk"][k];
    std::cout << scene << " seed " << k + 1 << ": rtk fix " << Num(rtk, "fix_rate") << ", 3dla-ne fix "
              << Num(ne, "fix_rate") << ", wrong " << Num(ne, "wrong_fix_rate") << ", err3d "
              << Num(ne, "err3d_mean") << " m, nlos P/R " << Num(ne, "nlos_precision") << "/"
              << Num(ne, "nlos_recall") << "\n";
    EXPECT_GE(Num(ne, "fix_rate"), 2.25 * Num(rtk, "fix_rate"));
    EXPECT_GE(Num(ne, "fix_rate"), Num(rtk, "fix_rate") + 0.15);
    EXPECT_LE(Num(ne, "wrong_fix_rate"), 0.01);
    EXPECT_LE(Num(ne, "err3d_mean"), 0.5);
    EXPECT_GE(Num(ne, "availability"), 0.999);
    EXPECT_GE(Num(ne, "nlos_precision"), nlos_goal);
    EXPECT_GE(Num(ne, "nlos_recall"), nlos_goal);
  }
  EXPECT_LT(Num(m["rtk"][0], "fix_rate"), Num(m["3dla"][0], "fix_rate"));
  EXPECT_LT(Num(m["3dla"][0], "fix_rate"), Num(m["3dla-ne"][0], "fix_rate"));
  EXPECT_LT(Num(m["3dla-ne"][0], "err3d_mean"), Num(m["lc"][0], "err3d_mean"));
  EXPECT_LT(Num(m["3dla-ne"][0], "err3d_mean"), Num(m["lio"][0], "err3d_mean"));
  EXPECT_LT(Num(m["3dla-cl"][0], "fix_rate"), Num(m["3dla-ne"][0], "fix_rate"));
  // RTKLIB: at least 2.25x its fix rate and 15 points above it, every seed.
  for (size_t k = 0; k < m["rtklib"].size() && k < m["3dla-ne"].size(); ++k) {
    std::cout << scene << " seed " << k + 1 << ": RTKLIB fix " << Num(m["rtklib"][k], "fix_rate")
              << "\n";
    EXPECT_GE(Num(m["3dla-ne"][k], "fix_rate"), 2.25 * Num(m["rtklib"][k], "fix_rate"));
    EXPECT_GE(Num(m["3dla-ne"][k], "fix_rate"), Num(m["rtklib"][k], "fix_rate") + 0.15);
  }
  // Table 2: the drifted map worse than a 20-keyframe map, worse than the 60-keyframe default.
  std::cout << scene << " Table 2 err3d: 60 " << Num(m["3dla-ne"][0], "err3d_mean") << ", 20 "
            << Num(m["pcm20"][0], "err3d_mean") << ", drifted " << Num(m["drifted"][0], "err3d_mean")
            << "\n";
  EXPECT_LT(Num(m["3dla-ne"][0], "err3d_mean"), Num(m["pcm20"][0], "err3d_mean"));
  EXPECT_LT(Num(m["pcm20"][0], "err3d_mean"), Num(m["drifted"][0], "err3d_mean"));
  // Fig. 11: the ADOP falls as the VS weight rises.
  std::cout << scene << " Fig. 11 ADOP: " << Num(m["vs0"][0], "adop_mean") << " / "
            << Num(m["vs1"][0], "adop_mean") << " / " << Num(m["vs2.5"][0], "adop_mean") << "\n";
  EXPECT_GT(Num(m["vs0"][0], "adop_mean"), Num(m["vs1"][0], "adop_mean"));
  EXPECT_GT(Num(m["vs1"][0], "adop_mean"), Num(m["vs2.5"][0], "adop_mean"));
  fs::remove_all(root);
}

TEST(TdlaValidation, UrbanCanyon1Goals) { RunScene("urban_canyon_1", 0.9); }
TEST(TdlaValidation, UrbanCanyon2Goals) { RunScene("urban_canyon_2", 0.8); }

}  // namespace
}  // namespace canyon::tdla
