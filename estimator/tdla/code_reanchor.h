// Re-anchoring the map offset on the DD code (our addition, session 9; docs/tdla.md).
//
// The map offset (map_offset_factor.h) follows the world through a random walk of a few
// centimetres per metre, and the DD codes are gated at max_code_innovation_m (30 m) against
// the window's prediction. Both assume the LIO keeps track. When it loses track through a long
// GNSS outage (urban_canyon_2 seed 3: a 30 s stretch without usable satellites, the LIO 50-70 m
// off after it), the DD codes of the next epochs fall beyond the gate, the window never sees
// GNSS again and drifts on (5 km after 8 minutes). When a third or more of an epoch's DD codes
// are beyond the gate, CodeOffsetCorrection finds the shift of the antenna that the DD codes
// want (Gauss-Newton on the 3 offset components, Cauchy-reweighted so a few NLOS codes do not
// set it); a shift of min_shift_m or more that fits most codes (60 % within 3 sigma) says the
// window, not a satellite, is off, and the caller moves the frame's
// offset by it and loosens the random walk from the previous frame to that jump. (A 49 m
// error puts only 3 of 7 DD codes beyond 30 m: each sees it through a difference of two
// lines of sight.)
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "estimator/tdla/dd_code_factor.h"

namespace canyon::tdla {

struct CodeReanchorOptions {
  double gate_m = 30.0;        // a DD code innovation beyond this is "beyond the gate"
  int min_pairs = 7;  // fewer DD codes: never (in a canyon a few reflected codes can agree)
  double cauchy_sigmas = 3.0;  // IRLS weight 1 / (1 + (r / c)^2) on the whitened residual,
                               // c = this, then 1
  double max_inlier_sigmas = 3.0;    // after the shift, |r| below this is an inlier
  double min_inlier_fraction = 0.6;  // and at least this share of the codes must be one
  double min_shift_m = 10.0;       // a smaller shift is left to the window
  int max_iterations = 10;
};

// The ENU shift of the antenna (to add to `offset_enu_m`) when a third or more of the DD codes
// are beyond the gate at the given poses and offset, the shifted solution fits them
// (min_inlier_fraction within max_inlier_sigmas) and the shift is at least min_shift_m;
// nullopt otherwise.
std::optional<Eigen::Vector3d> CodeOffsetCorrection(const std::vector<DdCodeMeasurement>& codes,
                                                    const double* pose_k, const double* pose_k1,
                                                    const double* offset_enu_m,
                                                    const CodeReanchorOptions& options);

}  // namespace canyon::tdla
