// Fault detection and exclusion on the single-differenced code: the RTK's guard against NLOS
// and multipath code outliers (docs/rtk.md, "Code FDE").
//
// Model per observation i (rover minus base, one row per satellite and frequency):
//   sd_code_i = sd_range_i(p) + c_g + e_i,   e_i ~ N(0, var_code_i),
// with p the rover position and c_g one SD receiver clock per DD group and frequency (the DD
// group of master_selection.h). This is the DD code problem with the clock kept as an unknown
// instead of differenced away: the position estimate is the same, but the rows are independent,
// so the master satellite can be tested like any other. Global test: chi2 = sum v_i^2/var_i
// against the chi-square quantile (1 - alpha, m - 3 - groups); while it fails, the satellite
// whose rows give the largest generalised w-test (Baarda, its rows tested together; see the
// .cc) loses all its rows, as SPP does (estimator/spp/wls_fde.h) — a reflected signal
// delays every frequency of the satellite. Stops at redundancy `min_redundancy` or
// `max_exclusions` satellites.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "estimator/rtk/rtk_options.h"
#include "estimator/rtk/sd_epoch.h"

namespace canyon {

struct SdCodeFdeResult {
  bool valid = false;                 // converged with at least 4 + groups - 1 rows
  Eigen::Vector3d p_ecef_m = Eigen::Vector3d::Zero();
  std::vector<bool> excluded;         // per observation of the epoch (all rows of a satellite)
  int num_excluded_sats = 0;
  int num_rows = 0;                   // rows in the final solution
  double chi2 = 0.0, chi2_threshold = 0.0;
  bool chi2_passed = false;
};

// Rows: observations above the mask with code and not already `epoch->excluded`. Leaves the
// rover side of `epoch` (UpdateRover) at the final solution when valid, else at p_start.
SdCodeFdeResult SdCodeFde(const Eigen::Vector3d& p_start_ecef_m, const RtkOptions& options,
                          SdEpoch* epoch);

}  // namespace canyon
