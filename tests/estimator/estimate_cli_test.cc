// `canyon estimate` end to end: output files, read-back, exit codes on bad input.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/solution/pos_file.h"
#include "core/staged_output.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon::test {
namespace {

namespace fs = std::filesystem;

std::string Gsi(const std::string& f) {
  return DataPath("real/rtklib_gsi_0759_3040/" + f).string();
}

TEST(EstimateCli, SppWritesReadablePosCsvAndRunJson) {
  CANYON_REQUIRE_DATA(DataPath("real/rtklib_gsi_0759_3040"));
  const fs::path out = TempDir("estimate_cli_spp");
  const CommandResult r = RunCanyon("estimate --rover " + Gsi("07590920.05o") + " --nav " +
                                    Gsi("07590920.05n") + " -m spp -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  Result<PosFile> pos = ReadPosFile(out / "solution.pos");
  ASSERT_TRUE(pos.ok()) << pos.error().ToString();
  EXPECT_GE(pos->records.size(), 110u);
  for (const PosRecord& p : pos->records) {
    EXPECT_EQ(p.quality, 5);
    EXPECT_NEAR(p.pos_ecef_m.norm(), 6.371e6, 3e4);
  }
  Result<std::string> csv = ReadFile(out / "solution.csv");
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(csv->rfind("week,tow,valid,source", 0), 0u);
  EXPECT_EQ(std::count(csv->begin(), csv->end(), '\n'), 121);  // header + 120 epochs
  Result<std::string> run = ReadFile(out / "run.json");
  ASSERT_TRUE(run.ok());
  const auto j = nlohmann::json::parse(*run);
  EXPECT_EQ(j["method"], "spp");
  EXPECT_EQ(j["epochs"], 120);
  EXPECT_TRUE(j["timings_s"].contains("estimate"));
  // No staging folder left behind.
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().rfind(".staging", 0), std::string::npos);
  }
}

TEST(EstimateCli, DatasetFolderForm) {
  CANYON_REQUIRE_DATA(DataPath("real/rtklib_gsi_0759_3040"));
  const fs::path ds = TempDir("estimate_cli_dataset");
  fs::create_directories(ds / "gnss");
  fs::create_symlink(Gsi("07590920.05o"), ds / "gnss" / "rover.obs");
  fs::create_symlink(Gsi("07590920.05n"), ds / "gnss" / "nav.rnx");
  const CommandResult r = RunCanyon("estimate " + ds.string() + " -m spp -o " +
                                    (ds / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  Result<PosFile> pos = ReadPosFile(ds / "out" / "solution.pos");
  ASSERT_TRUE(pos.ok());
  EXPECT_GE(pos->records.size(), 110u);
}

TEST(EstimateCli, BadInputExitsTwo) {
  const fs::path dir = TempDir("estimate_cli_bad");
  const std::string out = " -o " + (dir / "out").string();
  // Missing files.
  CommandResult r = RunCanyon("estimate --rover /nonexistent/r.obs --nav /nonexistent/n.nav" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nonexistent"), std::string::npos);
  EXPECT_EQ(RunCanyon("estimate -m spp" + out).status, 2);  // neither dataset nor rover
  // 3dla options are checked before any file is read.
  r = RunCanyon("estimate /nonexistent -m 3dla-ne --code-outlier-sigma=-1" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--code-outlier-sigma"), std::string::npos) << r.output;
  r = RunCanyon("estimate /nonexistent -m 3dla-ne --cold-fix-max-adop=0" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--cold-fix-max-adop"), std::string::npos) << r.output;
  r = RunCanyon("estimate /nonexistent -m 3dla-ne --vs-map=sky" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--vs-map"), std::string::npos) << r.output;
  for (const char* opt : {"--lidar-loss", "--code-loss"}) {
    r = RunCanyon(std::string("estimate /nonexistent -m 3dla-ne ") + opt + "=l2" + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find(opt), std::string::npos) << r.output;
  }
  r = RunCanyon("estimate /nonexistent -m lio --lidar-loss=l1" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(dir / "out"));  // nothing half-written
  // A rover file without a RINEX header.
  std::ofstream(dir / "garbage.obs") << "this is not a RINEX file\n";
  std::ofstream(dir / "empty.nav");
  r = RunCanyon("estimate --rover " + (dir / "garbage.obs").string() + " --nav " +
                (dir / "empty.nav").string() + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("garbage.obs"), std::string::npos);
  if (fs::exists(DataPath("real/rtklib_gsi_0759_3040"))) {
    const std::string ok_in = " --rover " + Gsi("07590920.05o") + " --nav " + Gsi("07590920.05n");
    r = RunCanyon("estimate" + ok_in + " --nav " + (dir / "empty.nav").string() + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("empty.nav"), std::string::npos);
    EXPECT_EQ(RunCanyon("estimate" + ok_in + " --base-pos=1,2" + out).status, 2);
    EXPECT_EQ(RunCanyon("estimate" + ok_in + " --base-pos=a,b,c" + out).status, 2);
    EXPECT_EQ(RunCanyon("estimate" + ok_in + " -m nosuchmethod" + out).status, 2);
    EXPECT_EQ(RunCanyon("estimate" + ok_in + " --elevation-mask 95" + out).status, 2);
    r = RunCanyon("estimate" + ok_in + " --base-pos=-3978241.958,3382840.234,3649900.853" + out);
    EXPECT_EQ(r.status, 0) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "solution.pos.partial"));
}

}  // namespace
}  // namespace canyon::test
