// The LiDAR/IMU odometry: a sliding window of keyframes optimised with Ceres (docs/lio.md).
//
// Per sweep: IMU preintegration from the newest keyframe to the sweep end (the frame time),
// deskewing with the IMU-predicted motion, planar features, point-to-plane correspondences
// against the local feature map of recent keyframes, and a window solve (marginalisation prior,
// IMU factors between consecutive frames, point-to-plane factors of every frame), twice with
// fresh correspondences of the new frame. The frame becomes a keyframe after enough motion,
// rotation or time; else it is dropped after its estimate is output. A keyframe adds its
// features (in ENU, at its solved pose) to the local map; beyond the window size the oldest
// keyframe is marginalised into the prior (marginalization.h).
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "core/gnss_time.h"
#include "core/imu/imu_sample.h"
#include "estimator/lidar/scan_cloud.h"
#include "estimator/lio/keyframe_state.h"
#include "estimator/lio/lio_options.h"
#include "estimator/lio/window_extension.h"

namespace canyon::lio {

// Warnings and timings of a run (run.json).
struct LioStats {
  int sweeps = 0, frames = 0, keyframes = 0, marginalisations = 0, repropagations = 0;
  int skipped_empty_sweeps = 0;       // no usable points
  int nan_points_dropped = 0;         // non-finite points removed from sweeps
  int skipped_backwards_sweeps = 0;   // start time not after the previous sweep's
  int skipped_sweeps_without_imu = 0; // the IMU does not reach the sweep end
  int imu_backwards_samples = 0;      // dropped IMU samples (time not increasing)
  int imu_nonfinite_samples = 0;      // dropped IMU samples (NaN / inf)
  int imu_gaps = 0;                   // gaps > max_imu_gap_s (held with the next sample)
  int imu_only_frames = 0;            // too few matches: the frame follows the IMU prediction
  double deskew_s = 0, features_s = 0, correspondences_s = 0, optimisation_s = 0,
         marginalisation_s = 0, map_s = 0;
};

struct LioFrame {
  GpsTime time;  // sweep end
  KeyframeState state;
  bool keyframe = false;
  int features = 0, matches = 0;
};

class LioEstimator {
 public:
  // `imu` is cleaned here (non-increasing or non-finite samples dropped, gaps counted).
  // g_enu: gravity vector (down), w_ie_enu: earth rate (used when options.earth_rotation).
  LioEstimator(const LioOptions& options, std::vector<imu::ImuSample> imu,
               const Eigen::Vector3d& g_enu, const Eigen::Vector3d& w_ie_enu);
  ~LioEstimator();
  LioEstimator(const LioEstimator&) = delete;
  LioEstimator& operator=(const LioEstimator&) = delete;

  // The initial state (pose given; velocity and biases as known) at init.t.
  void Initialize(const KeyframeState& init);
  // One sweep (points in the LiDAR frame at their firing times). nullopt when skipped
  // (counted in stats()).
  std::optional<LioFrame> ProcessSweep(lidar::ScanCloud cloud);

  const LioStats& stats() const { return stats_; }

  // Tightly coupled factors in the same window (window_extension.h); not owned, nullptr = off.
  void SetExtension(WindowExtension* extension) { extension_ = extension; }

 private:
  struct Frame;
  std::shared_ptr<ImuPreintegration> Preintegrate(const KeyframeState& from, GpsTime t1) const;
  KeyframeState PredictFrom(const KeyframeState& from, const ImuPreintegration& pre,
                            GpsTime t1) const;
  void AddLidarFactors(Frame* f);
  void Solve(Frame* current, bool final_round = true);
  std::vector<WindowFrame> WindowFrames(Frame* current) const;
  void Repropagate(Frame* f, const KeyframeState& from);
  void MakeKeyframe(std::unique_ptr<Frame> f);
  void MarginalizeOldest();
  void SetInitialPrior(Frame* f);

  LioOptions options_;
  std::vector<imu::ImuSample> imu_;
  double imu_nominal_dt_s_ = 0.01;
  Eigen::Vector3d g_enu_, w_ie_enu_;
  std::optional<KeyframeState> init_;
  int64_t last_sweep_start_ns_ = INT64_MIN;
  int64_t next_id_ = 0;
  LioStats stats_;
  WindowExtension* extension_ = nullptr;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace canyon::lio
