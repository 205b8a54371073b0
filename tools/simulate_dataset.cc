#include "tools/simulate_dataset.h"
#include "tools/simulate_lidar.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/dataset_meta.h"
#include "core/geodesy.h"
#include "core/imu/imu_csv.h"
#include "core/rinex/rinex_nav.h"
#include "core/rinex/rinex_obs.h"
#include "core/staged_output.h"
#include "core/trajectory.h"
#include "core/version.h"
#include "scenes/mesh_io.h"
#include "scenes/scene_embedded.h"
#include "scenes/scene_loader.h"
#include "sensors/gnss/city_environment.h"
#include "sensors/gnss/gnss_run.h"
#include "sensors/gnss/gnss_truth_csv.h"
#include "sensors/imu/imu_faults.h"
#include "sensors/imu/imu_simulator.h"
#include "sim/trajectory.h"

namespace canyon::cli {
namespace fs = std::filesystem;
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Result<config::ImuModelOptions> ImuOptions(const config::ImuConfig& c) {
  const std::string profile = c.model == "mti10" ? "urbannav_mti10" : c.model;
  auto opt = config::ImuProfile(profile);
  if (!opt.ok()) return opt.error();
  opt->rate_hz = c.rate_hz;
  return opt;
}

nlohmann::json MetaJson(const config::SceneConfig& scene, const SimulateOptions& o,
                        const sensors::GnssRunOutput& gnss, double duration_s) {
  nlohmann::json j;
  j["software"] = {{"name", "canyon"}, {"version", kVersion}};
  j["scene"] = {{"name", scene.name}, {"path", scene.source_file.empty() ? std::string("(embedded)")
                                                                         : scene.source_file}};
  j["origin"] = {{"lat_deg", scene.origin.lat_deg}, {"lon_deg", scene.origin.lon_deg},
                 {"h_m", scene.origin.h_m}};
  j["start"] = {{"week", scene.start_time.week}, {"tow_s", scene.start_time.tow_s}};
  j["duration_s"] = duration_s;
  // The published base coordinate (what every estimator uses); the truth keeps the true one.
  j["base"] = {{"position_ecef_m", Vec(gnss.base_published_ecef_m)},
               {"rate_hz", scene.sensors.base.rate_hz},
               {"enabled", scene.sensors.base.enabled}};
  j["frames"] = {{"body", "IMU frame: x right, y forward, z up (UrbanNav)"},
                 {"enu_origin", "scene origin"}};
  j["gnss"] = {{"rate_hz", scene.sensors.gnss.rate_hz},
               {"signals", scene.sensors.gnss.receiver.signals},
               {"lever_arm_body_m", Vec(scene.sensors.gnss.lever_arm_body_m)},
               {"ephemeris", scene.sensors.gnss.ephemeris}};
  j["imu"] = {{"rate_hz", scene.sensors.imu.rate_hz}, {"model", scene.sensors.imu.model},
              {"enabled", scene.sensors.imu.enabled}};
  j["lidar"] = {{"enabled", scene.sensors.lidar.enabled && o.lidar}};
  // The nominal extrinsic and a calibrated time offset of 0 s: what the estimator is told
  // (core/dataset_meta.h); the simulated imperfections (docs/lidar.md) stay unknown to it.
  LidarMeta lidar;
  lidar.has_extrinsic = true;
  lidar.R_lidar_to_body = scene.sensors.lidar.RLidarToBody();
  lidar.p_lidar_in_body_m = scene.sensors.lidar.p_lidar_in_body_m;
  lidar.has_time_offset = true;
  lidar.time_offset_s = 0.0;
  WriteLidarMeta(lidar, &j["lidar"]);
  j["seeds"] = {{"city", scene.seeds.city}, {"gnss", scene.seeds.gnss}, {"base", scene.seeds.base},
                {"lidar", scene.seeds.lidar}, {"imu", scene.seeds.imu}};
  j["files"] = {{"rover_obs", "gnss/rover.obs"}, {"base_obs", "gnss/base.obs"},
                {"nav", "gnss/nav.rnx"}, {"trajectory", "truth/trajectory.csv"},
                {"gnss_truth", "truth/gnss.csv"}, {"gnss_base_truth", "truth/gnss_base.csv"},
                {"rcv_clock", "truth/rcv_clock.csv"}, {"rcv_clock_base", "truth/rcv_clock_base.csv"},
                {"imu", "imu.csv"}, {"imu_bias", "truth/imu_bias.csv"}, {"mesh", "scene/city.ply"}};
  return j;
}

}  // namespace

Result<config::SceneConfig> LoadSimulationScene(const SimulateOptions& o) {
  Result<config::SceneConfig> scene =
      o.scene_path.empty()
          ? config::ParseSceneConfigString(scenes::EmbeddedDefaultScene(),
                                           scenes::EmbeddedDefaultSceneName(), "")
          : config::LoadSceneConfig(o.scene_path);
  if (!scene.ok()) return scene.error();
  if (!scene->has_route) {
    return BadInput("the scene has no route: `canyon simulate` needs one", scene->source_file, 0,
                    "route");
  }
  if (o.seed) config::ApplyNoiseSeed(*o.seed, &scene.value());
  if (o.duration_s) {
    if (!(*o.duration_s > 0)) return BadInput("--duration must be positive");
    scene->route.duration_s = *o.duration_s;
  }
  return scene;
}

Result<SimulateSummary> RunSimulate(const SimulateOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto scene_cfg = LoadSimulationScene(o);
  if (!scene_cfg.ok()) return scene_cfg.error();
  const config::SceneConfig& cfg = *scene_cfg;
  const double duration_s = cfg.route.duration_s;

  auto scene = scenes::BuildScene(cfg);
  if (!scene.ok()) return scene.error();
  const LocalFrame frame(cfg.origin.ToGeodetic());
  auto trajectory = sim::Trajectory::Build(cfg.route, frame);
  if (!trajectory.ok()) return trajectory.error();
  auto nav = sensors::LoadSceneNavigation(cfg, duration_s);
  if (!nav.ok()) return nav.error();

  // GNSS in the city (blockage, foliage, reflections, moving vehicles): rover and base share it.
  auto city_env = sensors::CityEnvironment::Create(scene->city, frame, cfg.start_time.ToGpsTime(),
                                                   cfg.sensors.gnss.city);
  if (!city_env.ok()) return city_env.error();
  std::vector<std::string> warnings;
  if (Status s = sensors::CheckCityRun(**city_env, cfg, *trajectory, &warnings); !s.ok()) {
    return s.error();
  }
  for (const std::string& w : warnings) std::cerr << "canyon simulate: warning: " << w << "\n";
  auto staged = StagedOutput::Begin(o.out_dir);
  if (!staged.ok()) return staged.error();
  SimulateSummary summary;
  summary.duration_s = duration_s;

  auto gnss = sensors::RunGnss(cfg, *trajectory, duration_s, std::move(nav).value(), **city_env,
                               **city_env);
  if (!gnss.ok()) return gnss.error();
  summary.rover_epochs = static_cast<int>(gnss->rover.epochs.size());
  summary.base_epochs = static_cast<int>(gnss->base.epochs.size());
  for (Status s : {WriteRinexObs304(gnss->rover, staged->Path("gnss/rover.obs").string()),
                   WriteRinexObs304(gnss->base, staged->Path("gnss/base.obs").string()),
                   WriteRinexNav304(gnss->nav, staged->Path("gnss/nav.rnx").string()),
                   sensors::WriteGnssTruthCsv(staged->Path("truth/gnss.csv").string(), gnss->rover_truth),
                   sensors::WriteGnssTruthCsv(staged->Path("truth/gnss_base.csv").string(),
                                              gnss->base_truth),
                   sensors::WriteClockTruthCsv(staged->Path("truth/rcv_clock.csv").string(),
                                               gnss->rover_clock),
                   sensors::WriteClockTruthCsv(staged->Path("truth/rcv_clock_base.csv").string(),
                                               gnss->base_clock)}) {
    if (!s.ok()) return s.error();
  }

  // Truth trajectory at the GNSS epochs.
  std::vector<TruthRecord> truth;
  const GpsTime start = cfg.start_time.ToGpsTime();
  for (const ObsEpoch& e : gnss->rover.epochs) {
    truth.push_back(MakeTruthRecord(trajectory->At(e.time - start), start, frame,
                                    cfg.sensors.gnss.lever_arm_body_m));
  }
  if (Status s = WriteTrajectoryCsv(staged->Path("truth/trajectory.csv").string(), truth); !s.ok()) {
    return s.error();
  }

  // IMU.
  if (cfg.sensors.imu.enabled) {
    auto imu_opt = ImuOptions(cfg.sensors.imu);
    if (!imu_opt.ok()) return imu_opt.error();
    auto imu = sensors::SimulateImu(*trajectory, start, duration_s, *imu_opt, cfg.seeds.imu);
    if (!imu.ok()) return imu.error();
    if (cfg.sensors.imu.faults.any()) sensors::ApplyImuFaults(cfg.sensors.imu.faults, start, &*imu);
    summary.imu_samples = static_cast<int>(imu->samples.size());
    if (Status s = imu::WriteImuCsv(staged->Path("imu.csv").string(), imu->samples); !s.ok()) {
      return s.error();
    }
    if (Status s = imu::WriteImuBiasCsv(staged->Path("truth/imu_bias.csv").string(), imu->biases);
        !s.ok()) {
      return s.error();
    }
  }

  // LiDAR sweeps (its own random stream; never touches the GNSS or IMU draws).
  if (cfg.sensors.lidar.enabled && o.lidar) {
    auto sweeps = SimulateLidarSweeps(*scene, cfg, *trajectory, duration_s, o.export_pcd, *staged);
    if (!sweeps.ok()) return sweeps.error();
    summary.lidar_sweeps = *sweeps;
  }

  // The mesh the run used.
  if (Status s = scenes::ExportMesh(scene->city.static_mesh, staged->Path("scene/city.ply").string());
      !s.ok()) {
    return s.error();
  }
  const nlohmann::json meta = MetaJson(cfg, o, *gnss, duration_s);
  if (Status s = WriteFileAtomic(staged->Path("meta.json"), meta.dump(2) + "\n"); !s.ok()) return s.error();
  if (Status s = staged->Commit(); !s.ok()) return s.error();
  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return summary;
}

}  // namespace canyon::cli
