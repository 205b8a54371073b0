// The LiDAR calibration a dataset's meta.json tells the estimator (docs/dataset.md):
//   lidar.R_lidar_to_body    9 numbers, row-major: p_body = R * p_lidar + p_lidar_in_body_m
//   lidar.p_lidar_in_body_m  [x, y, z] (m, body = IMU frame: x right, y forward, z up)
//   lidar.time_offset_s      LiDAR clock minus GPST (s): a sweep stamped t started at
//                            t - time_offset_s
// `canyon simulate` writes the nominal values of the scene (its simulated imperfections stay
// unknown to the estimator, docs/lidar.md); `canyon urbannav` writes p_lidar_in_body_m and
// `extrinsics.lidar` {p_in_body_m, R_to_body (3 rows)}, read here as the fallback.
// Absent keys leave has_extrinsic / has_time_offset false and the defaults below (the UrbanNav
// extrinsic, no offset): the caller decides whether to warn.
#pragma once

#include <string>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "core/error.h"

namespace canyon {

struct LidarMeta {
  bool has_extrinsic = false;  // either key of the extrinsic was present
  Eigen::Matrix3d R_lidar_to_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_lidar_in_body_m{0.0, 0.0, 0.28};  // UrbanNav CENTER_LiDAR_T_IMU
  bool has_time_offset = false;
  double time_offset_s = 0.0;
};

// From a parsed meta.json. Errors (wrong shape, not a rotation, not finite) name `file` and
// the key.
Result<LidarMeta> ParseLidarMeta(const nlohmann::json& meta, const std::string& file);

// Writes the three keys into a meta.json `lidar` object (an object is made when it is null).
void WriteLidarMeta(const LidarMeta& lidar, nlohmann::json* lidar_object);

}  // namespace canyon
