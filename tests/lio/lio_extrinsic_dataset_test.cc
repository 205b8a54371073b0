// A dataset simulated with a NON-default LiDAR mounting (urban_canyon_1, the LiDAR turned 90 deg
// about the body z axis and moved to [0.35, -0.6, 1.1] m): `canyon simulate` writes that
// extrinsic into meta.json (it round-trips through core/dataset_meta.h), `canyon estimate -m lio`
// reads it and stays close to the truth, and the same sweeps with the meta.json keys removed
// (the UrbanNav default extrinsic, with a warning) end far from it. The time offset: sweeps
// restamped 100 ms late with lidar.time_offset_s = 0.1 give the same poses; told 0 s they lag.
// Simulates 8 s (validation).
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/dataset_meta.h"
#include "core/lidar/sweep_file.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in, nullptr, false);
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Estimate + evaluate; returns metrics.json (null on failure, with the output in *log).
json EstimateAndEvaluate(const fs::path& ds, const fs::path& out, std::string* log) {
  const CommandResult e = RunCanyon("estimate " + ds.string() + " -m lio -o " + out.string());
  *log = e.output;
  if (e.status != 0) return json();
  const CommandResult v = RunCanyon("evaluate " + out.string() + " --truth " + ds.string());
  *log += v.output;
  if (v.status != 0) return json();
  return ReadJson(out / "metrics.json");
}

TEST(LioExtrinsicDataset, NonDefaultMountingIsWrittenReadAndUsed) {
  const fs::path dir = TempDir("lio_extrinsic");
  std::string scene = Slurp(SourceRoot() / "scenes/data/urban_canyon_1.yaml");
  ASSERT_FALSE(scene.empty());
  const std::string lidar_line =
      "  lidar: {rate_hz: 10.0, model: hdl32e, p_lidar_in_body_m: [0.0, 0.0, 0.28]}";
  const size_t at = scene.find(lidar_line);
  ASSERT_NE(at, std::string::npos) << "urban_canyon_1.yaml changed";
  scene.replace(at, lidar_line.size(),
                "  lidar: {rate_hz: 10.0, model: hdl32e, p_lidar_in_body_m: [0.35, -0.6, 1.1], "
                "rpy_lidar_to_body_deg: [0.0, 0.0, 90.0]}");
  // Synthetic ephemerides: no shared data needed (the LIO does not use GNSS).
  scene = std::regex_replace(scene, std::regex(R"(gnss: \{rate_hz: 10\.0,)"),
                             "gnss: {ephemeris: synthetic, rate_hz: 10.0,");
  const fs::path scene_path = dir / "uc1_mount.yaml";
  std::ofstream(scene_path) << scene;
  const fs::path ds = dir / "ds";
  const CommandResult sim =
      RunCanyon("simulate " + scene_path.string() + " -o " + ds.string() + " --duration 8");
  ASSERT_EQ(sim.status, 0) << sim.output;

  // The extrinsic round-trips: meta.json holds the scene's nominal mounting (Rz(90 deg)).
  const json meta = ReadJson(ds / "meta.json");
  auto lm = ParseLidarMeta(meta, (ds / "meta.json").string());
  ASSERT_TRUE(lm.ok()) << lm.error().ToString();
  ASSERT_TRUE(lm->has_extrinsic);
  ASSERT_TRUE(lm->has_time_offset);
  Eigen::Matrix3d Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_LT((lm->R_lidar_to_body - Rz90).cwiseAbs().maxCoeff(), 1e-12) << lm->R_lidar_to_body;
  EXPECT_LT((lm->p_lidar_in_body_m - Eigen::Vector3d(0.35, -0.6, 1.1)).norm(), 1e-12);
  EXPECT_EQ(lm->time_offset_s, 0.0);  // nominal; the simulated 4 ms stays unknown

  std::string log;
  const json good = EstimateAndEvaluate(ds, dir / "out", &log);
  ASSERT_TRUE(good.is_object()) << log;
  EXPECT_EQ(log.find("using the UrbanNav LiDAR extrinsic"), std::string::npos) << log;
  EXPECT_EQ(ReadJson(dir / "out" / "run.json")["extrinsic"], "meta.json");
  const double good_mean = good["err3d_mean"].get<double>();
  const double good_max = good["err3d_max"].get<double>();
  // ~60 m driven: a working LIO stays within a few decimetres (measured 0.04 m mean).
  EXPECT_LT(good_mean, 0.25);
  EXPECT_LT(good_max, 0.5);

  // The time offset is applied: the sweeps restamped 100 ms late (LiDAR clock ahead) with
  // lidar.time_offset_s = 0.1 give exactly the same poses; told 0 s they lag the truth.
  const fs::path shifted = dir / "ds_shifted";
  fs::copy(ds, shifted, fs::copy_options::recursive);
  int restamped = 0;
  for (const auto& e : fs::directory_iterator(shifted / "lidar")) {
    const std::string name = e.path().filename().string();
    if (!name.ends_with(".bin") || name.ends_with(".labels.bin")) continue;
    auto sweep = lidar::ReadSweepFile(e.path());
    ASSERT_TRUE(sweep.ok()) << sweep.error().ToString();
    sweep->start_gpst_ns += 100'000'000;
    ASSERT_TRUE(lidar::WriteSweepFile(e.path(), *sweep).ok());
    ++restamped;
  }
  ASSERT_GT(restamped, 70);
  json meta_shift = meta;
  meta_shift["lidar"]["time_offset_s"] = 0.1;
  std::ofstream(shifted / "meta.json") << meta_shift.dump(2);
  const json same = EstimateAndEvaluate(shifted, dir / "out_shifted", &log);
  ASSERT_TRUE(same.is_object()) << log;
  EXPECT_EQ(Slurp(dir / "out_shifted" / "poses.csv"), Slurp(dir / "out" / "poses.csv"));
  meta_shift["lidar"]["time_offset_s"] = 0.0;
  std::ofstream(shifted / "meta.json") << meta_shift.dump(2);
  const json lagging = EstimateAndEvaluate(shifted, dir / "out_lagging", &log);
  ASSERT_TRUE(lagging.is_object()) << log;
  // 100 ms at 8 m/s is 0.8 m of motion; the LiDAR matching takes back part of it (measured at
  // 50 ms: 0.17 m mean against 0.04 m).
  EXPECT_GT(lagging["err3d_mean"].get<double>(), good_mean + 0.1)
      << "told 0 s: " << lagging["err3d_mean"] << " m, good " << good_mean << " m";

  // The same sweeps told nothing: the default extrinsic (warned) is 90 deg and 1 m off.
  json stripped = meta;
  stripped["lidar"].erase("R_lidar_to_body");
  stripped["lidar"].erase("p_lidar_in_body_m");
  std::ofstream(ds / "meta.json") << stripped.dump(2);
  const json bad = EstimateAndEvaluate(ds, dir / "out_default", &log);
  ASSERT_TRUE(bad.is_object()) << log;
  EXPECT_NE(log.find("using the UrbanNav LiDAR extrinsic"), std::string::npos) << log;
  const double bad_mean = bad["err3d_mean"].get<double>();
  EXPECT_GT(bad_mean, 3.0 * good_mean + 0.2) << "good " << good_mean << " m, default " << bad_mean;
}

}  // namespace
}  // namespace canyon::test
