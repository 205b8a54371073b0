// Extension point of the LIO sliding window (lio_estimator.h) for tightly coupled methods
// (the 3DLA GNSS-RTK of estimator/tdla/tdla_window.h): the extension adds its own residual
// blocks (and parameter blocks) to the window's ONE Ceres problem before every solve, sees the
// solved problem after it, and is told which keyframe is marginalised so that it hands every
// residual touching that keyframe (or its own blocks dropped with it) to the marginalisation.
//
// Call order per processed sweep (after the first one, which only makes the first keyframe):
//   BeginFrame -> { OnLidarMatches -> AddToProblem -> [Solve] -> AfterSolve } x rounds
//   -> EndFrame(keyframe?) -> Marginalize + OnMarginalized (per dropped oldest keyframe).
// Frame pointers (pose, speed_bias) of a frame stay valid while it is in the window; those of
// a frame that EndFrame reports as not a keyframe become invalid after EndFrame.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/gnss_time.h"
#include "estimator/lidar/point_to_plane_factor.h"

namespace ceres {
class Problem;
}

namespace canyon::lio {

class MarginalizationInfo;

struct WindowFrame {
  int64_t id = -1;
  GpsTime t;
  double* pose = nullptr;        // [7] keyframe_state.h layout
  double* speed_bias = nullptr;  // [9]
};

class WindowExtension {
 public:
  virtual ~WindowExtension() = default;
  // A new frame, its state the IMU prediction; `window` = keyframes, oldest first.
  virtual void BeginFrame(const std::vector<WindowFrame>& window, const WindowFrame& current) = 0;
  // The frame's point-to-plane correspondences of this round (LiDAR frame points, ENU planes).
  virtual void OnLidarMatches(const WindowFrame& /*current*/,
                              const std::vector<lidar::PointToPlaneObservation>& /*obs*/) {}
  // Before a solve: add residual blocks to `problem` (it does not own cost, loss or manifold
  // objects). `frames` = window keyframes then the current frame; their blocks are added.
  virtual void AddToProblem(ceres::Problem* problem, const std::vector<WindowFrame>& frames) = 0;
  // After a solve, the problem still alive; `final_round` for the frame's last solve.
  virtual void AfterSolve(ceres::Problem* /*problem*/, const std::vector<WindowFrame>& /*frames*/,
                          bool /*final_round*/) {}
  // The frame was kept as a keyframe (then `points_lidar` is its deskewed sweep, LiDAR frame)
  // or dropped.
  virtual void EndFrame(const WindowFrame& current, bool keyframe,
                        const std::vector<Eigen::Vector3d>& points_lidar) = 0;
  // `oldest` is being marginalised: add to `info` every own residual block touching its pose or
  // speed_bias or a block in `drop`, and append own parameter blocks that go with it to `drop`.
  virtual void Marginalize(const WindowFrame& oldest, MarginalizationInfo* info,
                           std::vector<const double*>* drop) = 0;
  // Whether that marginalisation succeeded (false: the window keeps everything unchanged).
  virtual void OnMarginalized(const WindowFrame& oldest, bool ok) = 0;
};

}  // namespace canyon::lio
