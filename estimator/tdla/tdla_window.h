// The tightly coupled 3DLA GNSS-RTK window (the paper's Sec. III, docs/tdla.md): a
// lio::WindowExtension that puts, into the LIO's one Ceres problem,
//   - per GNSS epoch (attached to the frame whose time it precedes, interpolated between the
//     newest keyframe and that frame, eq. 14): DD code and DD carrier factors with the lever
//     arm, one DD ambiguity block per carrier pair (cycles), Doppler factors with one clock
//     drift block;
//   - the constant-ambiguity factor (15) from each DD ambiguity to the same pair's block of the
//     previous kept epoch, unless LLI or the triple difference (16-17) on the IMU-predicted
//     state flags a slip on either satellite;
//   - 200 randomly selected virtual satellites (point-to-plane on the frame's LiDAR
//     correspondences) per frame with the balancing weight (vs_balance.h);
// and hands all of them to the marginalisation with the oldest keyframe. Before the factors,
// satellites whose line of sight the sliding-window point-cloud map blocks are excluded (NLOS,
// nlos_map.h). After the frame's last solve: float ambiguities and their covariance from the
// window's information matrix, LAMBDA + ratio test, the fixed solution and ADOP with and
// without the VS (window_ambiguity.h). Keyframes enter the global pose graph with the fixed or
// float antenna as a prior; with the corrected map its poses re-place the NLOS map.
// Our additions (docs/tdla.md): a map offset per frame that the GNSS factors add to the LIO's
// map pose (map_offset_factor.h), fix and hold, and the fix gates (C/N0 against the template,
// chain age, ADOP).
// Ceres stays in tdla_window.cc.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/ephemeris/ephemeris_store.h"
#include "core/geodesy.h"
#include "core/observation.h"
#include "estimator/lambda/lambda.h"
#include "estimator/lidar/lidar_extrinsic.h"
#include "estimator/lio/robust_loss.h"
#include "estimator/lio/window_extension.h"
#include "estimator/rtk/rtk_solution.h"
#include "estimator/tdla/tdla_options.h"

namespace canyon::tdla {

struct TdlaWindowOptions {
  TdlaWeightOptions weights;
  VsOptions vs;
  NlosMapOptions nlos;
  TdSlipOptions slips;
  PoseGraphOptions graph;
  bool nlos_exclusion = true;        // 3dla-ne; false: 3dla, 3dla-cl
  bool corrected_map = true;         // --nlos-map corrected (pose graph) | drifted
  // The LiDAR/IMU-aided slip checks on the predicted state: the triple difference and the link
  // gate below (link_jump_gate_m). false: 3dla-cl, the LLI alone (session 19; before it 3dla-cl
  // kept the link gate, itself a check of the carrier against the LIO's prediction).
  bool lidar_slip_detection = true;
  bool triple_difference = true;     // with lidar_slip_detection; false: the link gate alone
  bool UsesTripleDifference() const { return lidar_slip_detection && triple_difference; }
  bool use_doppler = true;
  double elevation_mask_deg = 15.0;
  double max_code_innovation_m = 30.0;  // DD code at the prediction beyond this: dropped
  // A third or more of an epoch's DD codes (7 at least) beyond that gate and a consistent
  // shift at 3 epochs in a row: the window, not the satellites, is off (the LIO lost track);
  // the map offset is re-anchored on the codes (code_reanchor.h).
  bool code_reanchor = true;
  double max_link_gap_s = 2.0;          // no constant-ambiguity link across longer gaps
  // A link (or a master-change bridge) whose carried ambiguity is further than
  // link_jump_gate_m + link_jump_gate_mps * gap (metres along the DD line of sight) from the
  // one the predicted state implies has jumped (0 = off; also off without lidar_slip_detection).
  // The triple difference needs several signals to judge; this needs none: urban_canyon_2
  // seed 1's reflected master came back 9.4 m long after a 2 s gap, its one pair linked and
  // pulled the window 13 m east (docs/tdla.md "Cycle slips"). A jumped pair leaves the epoch and its satellite's carrier
  // (the master's when half its pairs jumped) leaves for carrier_suspect_s, as after a post-fit
  // carrier outlier; with link_jump_suspends false the pair starts a new chain instead.
  double link_jump_gate_m = 0.5;
  double link_jump_gate_mps = 1.0;
  bool link_jump_suspends = true;
  int min_fix_ambiguities = 4;          // LAMBDA needs at least this many DD ambiguities
  // Partial fixing: when the whole fixable set fails the tests below, the pairs with the
  // largest variance leave one by one (window_ambiguity.h PartialFixSubset).
  bool partial_fix = true;
  // The carrier master of a group stays while usable unless another satellite is this much
  // higher (a new master restarts every ambiguity chain of its group).
  double master_hysteresis_deg = 10.0;
  // When the master is lost anyway, a pair (s, w) of the new master w continues the chains of
  // (s, m) and (w, m) of the old master m: N_s,w = N_s,m - N_w,m (ambiguity_factor.h).
  bool bridge_master_changes = true;
  double ratio_threshold = 3.0;
  double min_success_rate = 0.0;  // bootstrapped success rate a fix needs beside the ratio
  double max_adop_cycles = 0.5;   // and the ADOP of its ambiguities at most this
  double max_fixed_phase_residual_cycles = 0.25;
  double max_phase_residual_m = 0.03;   // post-fit DD carrier above: outlier (NLOS / slip)
  double carrier_suspect_s = 1.0;       // an outlier's satellite loses its carrier this long
  // Post-fit DD code residual beyond this many sigmas: an outlier (0 = off, the default: on
  // urban_canyon_1 at 4 sigma it changed little, docs/tdla.md); the worst one per epoch takes
  // its satellite's code and carrier out for code_suspect_s.
  double max_code_residual_sigma = 0.0;
  // Robust loss of the DD code factors on the whitened residual, scale 1 sigma
  // (lio/robust_loss.h). Cauchy since session 9: urban_canyon_2's reflected codes (5-15 m on
  // LOS satellites, for seconds) kept the Huber window's float 1-3 m off in height, and no fix
  // came; docs/tdla.md.
  lio::RobustLoss code_loss = lio::RobustLoss::kCauchy;
  double code_suspect_s = 5.0;
  int nlos_map_batch_keyframes = 5;     // keyframes added to the NLOS map together
  // Map offset (map_offset_factor.h): the GNSS sees map pose + delta, delta a random walk.
  bool map_offset = true;
  double map_offset_rw_m_per_sqrt_s = 0.01;  // random walk in time
  double map_offset_rw_m_per_sqrt_m = 0.1;   // and in distance travelled
  double map_offset_prior_sigma_m = 0.1;  // delta of the first frame (the initial pose's error)
  // Drift rate (map_offset_factor.h; --map-offset drift): delta's step follows a per-frame
  // slope rho (m per m driven) with its own random walk, the first frame's rho has a zero
  // prior, and delta's own random walk in distance is tighter in height (the slope carries
  // the steady part of the drift; the LIO's height drifts smoothly, its horizontal jumps).
  bool map_offset_drift_rate = true;
  // The rate in the vehicle's yawed frame (forward, left, up; map_offset_factor.h) instead of
  // ENU: a LiDAR mounting error drifts the same way in the vehicle's frame on every street
  // (--map-offset drift-vehicle). Off by default: on the seed-1 runs of session 13 it gained
  // on urban_canyon_2 (8.62 against 8.43 % fixed, 1.52 against 1.60 m) and lost on
  // urban_canyon_1 (90.75 against 92.68 %, 0.089 against 0.075 m).
  bool drift_rate_vehicle_frame = false;
  double drift_rw_up_m_per_sqrt_m = 0.05;  // replaces map_offset_rw_m_per_sqrt_m for up
  double map_offset_rate_prior_sigma = 0.01;      // rho of the first frame (m/m)
  double map_offset_rate_rw_per_sqrt_m = 1.5e-4;  // rho's random walk (m/m per sqrt(m))
  // Pairs whose C/N0 (satellite or master) is further below the line-of-sight template than
  // this stay float (partial fixing).
  double fix_max_cn0_deficit_db = 5.0;
  double min_lock_s = 2.0;  // an ambiguity chain this old at least before it is fixed
  // A cold fix (fewer than min_fix_ambiguities of its pairs on a held chain: the first fix
  // after a float stretch; cold_fix_gate.h) needs an ADOP of at most cold_fix_max_adop_cycles
  // (>= max_adop_cycles: no extra limit) and LAMBDA's same integers on the shared pairs at
  // cold_fix_confirm_epochs consecutive frames (1 = at once, the default: the ADOP limit alone
  // did better on urban_canyon_1, docs/tdla.md).
  int cold_fix_confirm_epochs = 1;
  double cold_fix_max_adop_cycles = 0.4;
  // ...and at least this many DD carrier pairs in its epoch (0 = no limit) unless a fix was
  // taken within cold_fix_recent_s (the float then carries it by the LIO): it closes the
  // wrong cold fix of urban_canyon_2 seed 2 that kept hold_min_pairs off in session 14.
  int cold_fix_min_ambiguities = 7;
  double cold_fix_recent_s = 5.0;
  // Fix and hold: a validated fix's integers become priors (this sigma, cycles) on the
  // ambiguity chain; 0 = off (each fix stands alone).
  double hold_sigma_cycles = 0.02;
  // An epoch with fewer DD code pairs than this adds no GNSS factor (the LIO carries it)...
  int min_epoch_code_pairs = 4;
  // ...unless at least hold_min_pairs of its DD carrier pairs continue held chains (fix and
  // hold, linked to the previous kept epoch without a slip): those carriers (and their links)
  // stay, its codes and Doppler do not, and when their held integers fit the solved window
  // (max_fixed_phase_residual_cycles) the epoch is fixed on them. The same holds for an epoch
  // with too few fixable pairs for LAMBDA whose fixable pairs are all on held chains. A GNSS/INS
  // receiver keeps its RTK fix through such stretches; 3 pairs give the position in 3D from
  // the carriers alone. 0 = off (the epoch stays float or LIO-only). With 3 (the default since
  // session 15, with cold_fix_min_ambiguities) urban_canyon_1 gained 1.3-1.9 points on every
  // seed and urban_canyon_2 seed 1 doubled (docs/tdla.md "Status (session 15)").
  int hold_min_pairs = 3;
  int graph_window_nodes = 100;         // pose graph: newest nodes optimised per keyframe
  bool IsValid(std::string* why) const;
};

// A rover epoch and the base epoch paired with it (nullptr: none within the age limit).
struct GnssEpochInput {
  const ObsEpoch* rover = nullptr;
  const ObsEpoch* base = nullptr;
};

// What a processed frame gives (one per frame, at the frame time).
struct TdlaFrameOutput {
  GpsTime time;
  int64_t frame_id = -1;
  bool keyframe = false;
  RtkQuality quality = RtkQuality::kSingle;  // kFix, kFloat, kSingle (= no GNSS in the window)
  Eigen::Vector3d p_antenna_enu_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_enu_m = Eigen::Vector3d::Zero();
  int num_sats = 0;           // satellites in DD carrier factors of the frame's epoch
  int num_nlos = 0;           // excluded as NLOS
  int num_ambiguities = 0;
  int num_slips = 0;          // LLI + TD
  int num_td_slips = 0;
  double ratio = 0.0, adop_cycles = 0.0, adop_no_vs_cycles = 0.0;
  bool has_gnss = false;      // an epoch attached to this frame
  std::vector<RtkSatRecord> sats;
};

struct TdlaStats {
  int epochs = 0, epochs_attached = 0, epochs_without_base = 0, epochs_few_sats = 0;
  int fixes = 0, fix_attempts = 0, fixes_rejected = 0, nlos_excluded = 0, td_slips = 0,
      lli_slips = 0, vs_factors = 0, code_gated = 0, graph_optimisations = 0, phase_outliers = 0,
      code_outliers = 0, vs_candidates = 0, cold_fixes_waiting = 0, code_reanchors = 0,
      partial_fixes = 0, master_changes = 0, codes_deweighted = 0, held_fixes = 0,
      held_only_epochs = 0, link_jumps = 0;
  double gnss_prep_s = 0, nlos_s = 0, ambiguity_s = 0, pose_graph_s = 0, vs_s = 0;
};

class TdlaWindow : public lio::WindowExtension {
 public:
  TdlaWindow(const TdlaWindowOptions& options, const LocalFrame& frame,
             const Eigen::Vector3d& lever_arm_body_m, const lidar::LidarExtrinsic& extrinsic,
             std::vector<GnssEpochInput> epochs, const EphemerisStore* eph,
             const ObsHeader& rover_header, const ObsHeader& base_header,
             const Eigen::Vector3d& p_base_ecef_m,
             std::vector<std::pair<GpsTime, Eigen::Vector3d>> gyro_radps);
  ~TdlaWindow() override;

  void BeginFrame(const std::vector<lio::WindowFrame>& window,
                  const lio::WindowFrame& current) override;
  void OnLidarMatches(const lio::WindowFrame& current,
                      const std::vector<lidar::PointToPlaneObservation>& obs) override;
  void AddToProblem(ceres::Problem* problem, const std::vector<lio::WindowFrame>& frames) override;
  void AfterSolve(ceres::Problem* problem, const std::vector<lio::WindowFrame>& frames,
                  bool final_round) override;
  void EndFrame(const lio::WindowFrame& current, bool keyframe,
                const std::vector<Eigen::Vector3d>& points_lidar) override;
  void Marginalize(const lio::WindowFrame& oldest, lio::MarginalizationInfo* info,
                   std::vector<const double*>* drop) override;
  void OnMarginalized(const lio::WindowFrame& oldest, bool ok) override;

  // Outputs of the frames processed since the last call (moved out).
  std::vector<TdlaFrameOutput> TakeOutputs();
  const TdlaStats& stats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  TdlaStats stats_;
};

}  // namespace canyon::tdla
