#include "core/dataset_meta.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/config/lidar_config.h"

namespace canyon {
namespace {

using nlohmann::json;

Result<Eigen::Vector3d> Vec3(const json& j, const std::string& file, const std::string& key) {
  if (!j.is_array() || j.size() != 3) return BadInput("must be [x, y, z]", file, 0, key);
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    if (!j[k].is_number()) return BadInput("must be [x, y, z] numbers", file, 0, key);
    v[k] = j[k].get<double>();
  }
  if (!v.allFinite()) return BadInput("must be finite", file, 0, key);
  return v;
}

// 9 numbers row-major, or 3 rows of 3.
Result<Eigen::Matrix3d> Mat3(const json& j, const std::string& file, const std::string& key) {
  Eigen::Matrix3d R;
  if (j.is_array() && j.size() == 9) {
    for (int k = 0; k < 9; ++k) {
      if (!j[k].is_number()) return BadInput("must be 9 numbers (row-major)", file, 0, key);
      R(k / 3, k % 3) = j[k].get<double>();
    }
  } else if (j.is_array() && j.size() == 3) {
    for (int r = 0; r < 3; ++r) {
      if (!j[r].is_array() || j[r].size() != 3) return BadInput("must be 3 rows of 3", file, 0, key);
      for (int c = 0; c < 3; ++c) {
        if (!j[r][c].is_number()) return BadInput("must be numbers", file, 0, key);
        R(r, c) = j[r][c].get<double>();
      }
    }
  } else {
    return BadInput("must be 9 numbers (row-major) or 3 rows of 3", file, 0, key);
  }
  std::string why;
  if (!config::IsRotationMatrix(R, &why)) return BadInput(why, file, 0, key);
  return R;
}

}  // namespace

Result<LidarMeta> ParseLidarMeta(const json& meta, const std::string& file) {
  LidarMeta m;
  if (!meta.is_object()) return BadInput("meta.json is not an object", file);
  const json* lidar = meta.contains("lidar") && meta["lidar"].is_object() ? &meta["lidar"] : nullptr;
  const json* ext = nullptr;
  if (meta.contains("extrinsics") && meta["extrinsics"].is_object() &&
      meta["extrinsics"].contains("lidar") && meta["extrinsics"]["lidar"].is_object()) {
    ext = &meta["extrinsics"]["lidar"];
  }
  if (lidar != nullptr && lidar->contains("p_lidar_in_body_m")) {
    auto v = Vec3((*lidar)["p_lidar_in_body_m"], file, "lidar.p_lidar_in_body_m");
    if (!v.ok()) return v.error();
    m.p_lidar_in_body_m = *v;
    m.has_extrinsic = true;
  } else if (ext != nullptr && ext->contains("p_in_body_m")) {
    auto v = Vec3((*ext)["p_in_body_m"], file, "extrinsics.lidar.p_in_body_m");
    if (!v.ok()) return v.error();
    m.p_lidar_in_body_m = *v;
    m.has_extrinsic = true;
  }
  if (lidar != nullptr && lidar->contains("R_lidar_to_body")) {
    auto R = Mat3((*lidar)["R_lidar_to_body"], file, "lidar.R_lidar_to_body");
    if (!R.ok()) return R.error();
    m.R_lidar_to_body = *R;
    m.has_extrinsic = true;
  } else if (ext != nullptr && ext->contains("R_to_body")) {
    auto R = Mat3((*ext)["R_to_body"], file, "extrinsics.lidar.R_to_body");
    if (!R.ok()) return R.error();
    m.R_lidar_to_body = *R;
    m.has_extrinsic = true;
  }
  if (lidar != nullptr && lidar->contains("time_offset_s")) {
    const json& t = (*lidar)["time_offset_s"];
    if (!t.is_number() || !std::isfinite(t.get<double>())) {
      return BadInput("must be a finite number (s)", file, 0, "lidar.time_offset_s");
    }
    m.time_offset_s = t.get<double>();
    if (std::abs(m.time_offset_s) > 1.0) {
      return BadInput("|offset| above 1 s is not a LiDAR-IMU offset", file, 0, "lidar.time_offset_s");
    }
    m.has_time_offset = true;
  }
  return m;
}

void WriteLidarMeta(const LidarMeta& m, json* lidar) {
  if (lidar->is_null()) *lidar = json::object();
  json R = json::array();
  for (int k = 0; k < 9; ++k) R.push_back(m.R_lidar_to_body(k / 3, k % 3));
  (*lidar)["R_lidar_to_body"] = R;
  (*lidar)["p_lidar_in_body_m"] = {m.p_lidar_in_body_m.x(), m.p_lidar_in_body_m.y(),
                                   m.p_lidar_in_body_m.z()};
  (*lidar)["time_offset_s"] = m.time_offset_s;
}

}  // namespace canyon
