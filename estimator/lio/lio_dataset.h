// What the LiDAR-inertial methods (-m lio, lc, 3dla*) read from a dataset folder besides the
// sensor streams: meta.json (origin, GNSS lever arm, LiDAR extrinsic and time offset, base
// position, IMU earth-rotation flag), the LiDAR sweep list and the initial state (docs/lio.md).
// One reader for all of them, so every method sees the same extrinsic and time offset.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/dataset_meta.h"
#include "core/error.h"
#include "core/geodesy.h"
#include "core/gnss_time.h"
#include "estimator/lidar/lidar_extrinsic.h"
#include "estimator/lio/keyframe_state.h"

namespace canyon::lio {

struct LioDatasetMeta {
  Geodetic origin;
  Eigen::Vector3d lever_arm_m = Eigen::Vector3d::Zero();  // GNSS antenna in the body frame
  LidarMeta lidar;  // extrinsic and time offset (core/dataset_meta.h)
  std::optional<Eigen::Vector3d> base_ecef_m;  // base.position_ecef_m when present
  bool earth_rotation = true;

  lidar::LidarExtrinsic Extrinsic() const;
  int64_t LidarTimeOffsetNs() const;  // subtract from sweep stamps: LiDAR clock -> GPST
  // Warnings for the keys that fell back to defaults (run.json), empty when all were present.
  std::vector<std::string> FallbackWarnings() const;
};

// DATASET/meta.json. Errors name the file and the key.
Result<LioDatasetMeta> ReadLioDatasetMeta(const std::filesystem::path& dataset);

// "e,n,u,qw,qx,qy,qz[,ve,vn,vu]" (body, ENU of the dataset origin) at time t.
Result<KeyframeState> ParseInitPose(const std::string& text, GpsTime t);

// The initial state: `init_pose` at t_first_imu when given, else the FIRST row of
// DATASET/truth/trajectory.csv (the paper initialises from the first reference pose; no other
// truth is read). `source` says which.
Result<KeyframeState> InitialState(const std::filesystem::path& dataset,
                                   const std::string& init_pose, GpsTime t_first_imu,
                                   std::string* source);

// DATASET/lidar/*.bin sweeps (not the .labels.bin truth), in name (= time) order.
std::vector<std::filesystem::path> SweepFiles(const std::filesystem::path& lidar_dir);

}  // namespace canyon::lio
