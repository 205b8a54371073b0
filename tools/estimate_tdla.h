// `canyon estimate DATASET -m lc -o OUT`: loosely coupled GNSS-RTK + LIO (docs/tdla.md).
//
// Runs the conventional RTK (tools/estimate_rtk.h) into OUT/rtk/ and the LIO
// (tools/estimate_lio.h) into OUT/lio/, then fuses them causally in the global pose graph of
// estimator/tdla/pose_graph.h: every LIO frame is a node (relative LIO poses as edges), every
// RTK fixed/float solution within 20 ms of a frame an antenna position prior; after each
// prior the newest 100 nodes are optimised and the frame's antenna position is output
// (Q 1 when its prior was fixed, 2 float, 5 LIO only). Writes OUT/solution.pos,
// OUT/satellites.csv (the RTK run's; lc flags no NLOS) and OUT/run.json with per-stage timings.
//
// `-m 3dla | 3dla-ne | 3dla-cl`: the tightly coupled window of estimator/tdla/tdla_run.h with
// the options below (docs/tdla.md, "Methods").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimator/lio/lio_options.h"
#include "estimator/tdla/tdla_options.h"
#include "estimator/tdla/tdla_window.h"

namespace canyon::cli {

struct TdlaEstimateInputs {
  std::string method;  // "lc"
  std::string dataset;
  std::string rover, base;
  std::vector<std::string> navs;
  std::optional<Eigen::Vector3d> base_pos;
  std::string out;
  double elevation_mask_deg = 15.0;
  std::string init_pose;     // LIO, as -m lio
  int lio_window = 10;
  double lio_max_duration_s = 0.0;
  int pcm_window = 60;       // --pcm-window: keyframes of the NLOS point-cloud map (3dla-ne)
  double vs_weight = 1.0;    // --vs-weight (3dla methods)
  std::string nlos_map = "corrected";  // --nlos-map corrected | drifted (3dla-ne)
  // --doppler-ratio: sigma_Doppler (m/s) / sigma_code (m)
  double doppler_ratio = tdla::TdlaWeightOptions{}.doppler_to_code_ratio;
  std::string map_offset = "drift";  // --map-offset drift | drift-vehicle | on | off (3dla methods)
  double code_outlier_sigma = 0.0;  // --code-outlier-sigma: post-fit DD code check (0 = off)
  // --cold-fix-confirm N: frames a cold fix must repeat its integers; --cold-fix-max-adop: the
  // ADOP limit of a cold fix (cycles)
  int cold_fix_confirm = tdla::TdlaWindowOptions{}.cold_fix_confirm_epochs;
  double cold_fix_max_adop = tdla::TdlaWindowOptions{}.cold_fix_max_adop_cycles;
  std::string vs_map = "fixed";  // --vs-map fixed | lio | nlos: where the VS planes come from
  std::string lidar_loss = "cauchy";  // --lidar-loss huber | cauchy (the LIO's point-to-plane)
  std::string code_loss = "cauchy";   // --code-loss huber | cauchy (3dla*: DD code)
  std::string partial_fix = "on";     // --partial-fix on | off (3dla*)
  double nlos_cn0_margin_db = tdla::NlosMapOptions{}.cn0_margin_db;  // --nlos-cn0-margin
  double nlos_cn0_only_margin_db = tdla::NlosMapOptions{}.cn0_only_margin_db;  // --nlos-cn0-only-margin
  int ground_patch_window = lio::LioOptions{}.features.max_patch_half_window;  // --ground-patch-window
  double code_cn0_margin_db = tdla::NlosMapOptions{}.code_deweight_margin_db;  // --code-cn0-margin
  // --offset-rw-horizontal, --offset-rw-up (m per sqrt(m) driven), --min-code-pairs
  double offset_rw_horizontal = tdla::TdlaWindowOptions{}.map_offset_rw_m_per_sqrt_m;
  double offset_rw_up = tdla::TdlaWindowOptions{}.drift_rw_up_m_per_sqrt_m;
  int min_code_pairs = tdla::TdlaWindowOptions{}.min_epoch_code_pairs;
  int vs_map_keyframes = tdla::VsOptions{}.fixed_map_keyframes;  // --vs-map-keyframes
  int hold_min_pairs = tdla::TdlaWindowOptions{}.hold_min_pairs;  // --hold-min-pairs
  int cold_fix_min_pairs = tdla::TdlaWindowOptions{}.cold_fix_min_ambiguities;  // --cold-fix-min-pairs
  // --phase-ratio: sigma_code / sigma_phase (the paper: 100)
  double phase_ratio = tdla::TdlaWeightOptions{}.code_to_phase_ratio;
  // --ambiguity-ratio: sigma_N / sigma_phase of the constant-ambiguity link (the paper: 1)
  double ambiguity_ratio = tdla::TdlaWeightOptions{}.ambiguity_to_phase_ratio;
  double nlos_hold_s = tdla::NlosMapOptions{}.flag_hold_s;  // --nlos-hold (3dla-ne)
  double link_jump_gate_m = tdla::TdlaWindowOptions{}.link_jump_gate_m;  // --link-jump-gate
  std::string link_jump = "suspend";  // --link-jump: suspend | restart
  double td_threshold_cycles = tdla::TdSlipOptions{}.threshold_cycles;  // --td-threshold
  int lio_map_keyframes = lio::LioOptions{}.map_keyframes;  // --lio-map-keyframes
};

// Exit code: 0 done, 1 job failed, 2 bad input.
int RunTdlaEstimate(const TdlaEstimateInputs& in);

}  // namespace canyon::cli
