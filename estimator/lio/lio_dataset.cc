#include "estimator/lio/lio_dataset.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/trajectory.h"

namespace canyon::lio {
namespace fs = std::filesystem;
namespace {

Result<Eigen::Vector3d> Vec3(const nlohmann::json& j, const std::string& file,
                             const std::string& key) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() ||
      !j[2].is_number()) {
    return BadInput("must be [x, y, z]", file, 0, key);
  }
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

}  // namespace

lidar::LidarExtrinsic LioDatasetMeta::Extrinsic() const {
  lidar::LidarExtrinsic e;
  e.R_lidar_to_body = lidar.R_lidar_to_body;
  e.p_lidar_in_body_m = lidar.p_lidar_in_body_m;
  return e;
}

int64_t LioDatasetMeta::LidarTimeOffsetNs() const { return std::llround(lidar.time_offset_s * 1e9); }

std::vector<std::string> LioDatasetMeta::FallbackWarnings() const {
  std::vector<std::string> w;
  if (!lidar.has_extrinsic) {
    w.push_back(
        "meta.json has no lidar.R_lidar_to_body / lidar.p_lidar_in_body_m: using the UrbanNav "
        "LiDAR extrinsic (R = I, p = [0, 0, 0.28] m)");
  }
  if (!lidar.has_time_offset) w.push_back("meta.json has no lidar.time_offset_s: assuming 0 s");
  return w;
}

Result<LioDatasetMeta> ReadLioDatasetMeta(const fs::path& dataset) {
  const fs::path p = dataset / "meta.json";
  std::ifstream in(p);
  if (!in) return NotFound("meta.json not found", p.string());
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return BadInput("not valid JSON", p.string());
  LioDatasetMeta m;
  if (!j.contains("origin") || !j["origin"].is_object()) return BadInput("missing", p.string(), 0, "origin");
  const auto& o = j["origin"];
  for (const char* k : {"lat_deg", "lon_deg", "h_m"}) {
    if (!o.contains(k) || !o[k].is_number()) {
      return BadInput("missing number", p.string(), 0, std::string("origin.") + k);
    }
  }
  m.origin = {o["lat_deg"].get<double>() * kDegToRad, o["lon_deg"].get<double>() * kDegToRad,
              o["h_m"].get<double>()};
  if (j.contains("gnss") && j["gnss"].is_object() && j["gnss"].contains("lever_arm_body_m")) {
    auto v = Vec3(j["gnss"]["lever_arm_body_m"], p.string(), "gnss.lever_arm_body_m");
    if (!v.ok()) return v.error();
    m.lever_arm_m = *v;
  }
  auto lidar = ParseLidarMeta(j, p.string());
  if (!lidar.ok()) return lidar.error();
  m.lidar = *lidar;
  if (j.contains("base") && j["base"].is_object() && j["base"].contains("position_ecef_m")) {
    auto v = Vec3(j["base"]["position_ecef_m"], p.string(), "base.position_ecef_m");
    if (!v.ok()) return v.error();
    m.base_ecef_m = *v;
  }
  if (j.contains("imu") && j["imu"].is_object() && j["imu"].contains("earth_rotation") &&
      j["imu"]["earth_rotation"].is_boolean()) {
    m.earth_rotation = j["imu"]["earth_rotation"].get<bool>();
  }
  return m;
}

Result<KeyframeState> ParseInitPose(const std::string& text, GpsTime t) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x)) {
      return BadInput("--init-pose: '" + item + "' is not a number");
    }
    v.push_back(x);
  }
  if (v.size() != 7 && v.size() != 10) {
    return BadInput("--init-pose needs e,n,u,qw,qx,qy,qz[,ve,vn,vu], got " +
                    std::to_string(v.size()) + " numbers");
  }
  KeyframeState s;
  s.t = t;
  s.p_enu_m() = Eigen::Vector3d(v[0], v[1], v[2]);
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (q.norm() < 0.5) return BadInput("--init-pose: quaternion is not unit");
  s.q_enu_body() = q.normalized();
  if (v.size() == 10) s.v_enu_mps() = Eigen::Vector3d(v[7], v[8], v[9]);
  return s;
}

Result<KeyframeState> InitialState(const fs::path& dataset, const std::string& init_pose,
                                   GpsTime t_first_imu, std::string* source) {
  if (!init_pose.empty()) {
    if (source) *source = "--init-pose";
    return ParseInitPose(init_pose, t_first_imu);
  }
  auto rows = ReadTrajectoryCsv((dataset / "truth" / "trajectory.csv").string());
  if (!rows.ok()) return rows.error();
  if (rows->empty()) return BadInput("no truth rows for the initial pose; give --init-pose");
  const TruthRecord& r = rows->front();
  KeyframeState init;
  init.t = r.time;
  init.p_enu_m() = r.p_body_enu_m;
  init.q_enu_body() = r.q_body_to_enu.normalized();
  init.v_enu_mps() = r.v_body_enu_mps;
  if (source) *source = "truth/trajectory.csv first row";
  return init;
}

std::vector<fs::path> SweepFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 4 && name.ends_with(".bin") && !name.ends_with(".labels.bin")) {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace canyon::lio
