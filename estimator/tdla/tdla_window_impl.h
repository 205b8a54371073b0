// Private to tdla_window.cc, tdla_epoch_prep.cc and tdla_fix.cc: the window's bookkeeping
// (residual blocks it owns, ambiguity blocks, the GNSS epochs attached to a frame, frame
// records) and TdlaWindow::Impl. Not a public API.
#pragma once

#include "estimator/tdla/tdla_window.h"

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include <Eigen/Cholesky>
#include <ceres/ceres.h>

#include "estimator/dd/master_selection.h"
#include "estimator/lio/marginalization.h"
#include "estimator/rtk/range_model.h"
#include "estimator/rtk/rtk_options.h"
#include "estimator/rtk/sd_epoch.h"
#include "estimator/rtk/signal_plan.h"
#include "estimator/tdla/ambiguity_factor.h"
#include "estimator/tdla/cn0_template.h"
#include "estimator/tdla/cold_fix_gate.h"
#include "estimator/tdla/dd_carrier_factor.h"
#include "estimator/tdla/dd_code_factor.h"
#include "estimator/tdla/doppler_factor.h"
#include "estimator/tdla/gnss_weights.h"
#include "estimator/tdla/map_offset_factor.h"
#include "estimator/tdla/nlos_map.h"
#include "estimator/tdla/pose_graph.h"
#include "estimator/tdla/td_slip_detector.h"
#include "estimator/tdla/virtual_satellite_factor.h"
#include "estimator/tdla/vs_balance.h"
#include "estimator/tdla/window_ambiguity.h"
#include "estimator/tdla/window_information.h"

namespace canyon::tdla {
namespace window_internal {

using Clock = std::chrono::steady_clock;
inline double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr double kEpochToleranceS = 0.005;

using AmbKey = std::tuple<int, int, int>;  // sat index, master index, frequency slot

struct Residual {
  ceres::ResidualBlockId id = nullptr;
  std::unique_ptr<ceres::CostFunction> cost;
  const ceres::LossFunction* loss = nullptr;
  std::vector<double*> blocks;
  bool vs = false;
  bool pending = false;  // handed to a marginalisation in progress
  bool dropped = false;  // judged an outlier after its first solve: no longer in the problem
};

// A DD code factor of an epoch: its residual and the two observations it differences.
struct CodePair {
  int res_index = -1;
  int sat_obs = -1, master_obs = -1;
};

struct Amb {
  double value = 0.0;
  AmbKey key;
  int sat_obs = -1, master_obs = -1;
  int res_index = -1;      // its carrier residual in Epoch::res
  bool outlier = false;    // post-fit residual above max_phase_residual_m
  double cn0_deficit_db = 0.0;  // C/N0 below the line-of-sight template (worse of s and w)
  Amb* linked_to = nullptr;     // the previous kept epoch's block of the same pair (15)
  GpsTime chain_start;          // the epoch this unbroken chain of (15) links began
  bool held = false;            // a fix-and-hold prior is on this block
  // Its chain holds a fix-and-hold prior upstream: linked, unbroken, to a held block (at a
  // master change: both chains it continues).
  bool on_held_chain = false;
  DdCarrierMeasurement m;
  // Held here or upstream: a pair continuing this block is on a held chain.
  bool HeldOrOnHeldChain() const { return held || on_held_chain; }
};

struct Epoch {
  GpsTime t;
  double *pose_k = nullptr, *pose_k1 = nullptr;
  double* offset = nullptr;  // the frame's map offset (nullptr: no offset state)
  std::vector<std::unique_ptr<Amb>> ambs;
  double drift = 0.0;
  bool has_drift = false;
  double real_information = 0.0;
  int code_pairs = 0, nlos = 0, slips = 0, td_slips = 0;
  bool held_only = false;  // too few code pairs: only the carriers of held chains kept
  EpochLink link;
  SdEpoch sd;
  std::vector<TdSignal> td;
  std::vector<Residual> res;
  std::vector<CodePair> code;
  std::vector<RtkSatRecord> sats;
};

struct FrameRec {
  int64_t id = -1;
  double* pose = nullptr;
  std::array<double, 3> offset{0.0, 0.0, 0.0};  // map offset delta (ENU, m): world = map + delta
  std::vector<std::unique_ptr<Epoch>> epochs;
  std::vector<Residual> vs;
  std::array<double, 3> rate{0.0, 0.0, 0.0};  // its drift rate rho (m per m driven), when on
  double step_distance_m = 0.0;  // driven since the previous keyframe
  double step_yaw_rad = 0.0;     // the rate's frame for that step (0: ENU; drift_rate_vehicle_frame)
  Eigen::Vector3d step_sigma_m = Eigen::Vector3d::Zero();  // delta's step sigma from it (ENU)
  std::vector<Residual> offset_res;  // step from the previous keyframe's delta (and rho), or prior
  std::vector<Residual> holds;       // fix-and-hold priors on this frame's ambiguity blocks
  std::vector<std::pair<Amb*, double>> fixed;  // the validated integers of the frame's epoch
  TdlaFrameOutput out;
};

inline double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

inline bool Touches(const Residual& r, const std::set<const double*>& d) {
  if (r.dropped) return false;
  for (const double* b : r.blocks) {
    if (d.count(b) != 0) return true;
  }
  return false;
}

}  // namespace window_internal

using window_internal::Amb;
using window_internal::AmbKey;
using window_internal::Clock;
using window_internal::CodePair;
using window_internal::Epoch;
using window_internal::FrameRec;
using window_internal::kEpochToleranceS;
using window_internal::Median;
using window_internal::Residual;
using window_internal::Since;
using window_internal::Touches;

struct TdlaWindow::Impl {
  TdlaWindowOptions o;
  LocalFrame frame;
  Eigen::Vector3d lever;
  lidar::LidarExtrinsic extrinsic;
  LidarToBody vs_extrinsic;
  std::vector<GnssEpochInput> epochs;
  size_t next_epoch = 0;
  const EphemerisStore* eph;
  SignalPlan plan;
  RtkOptions rtk;
  std::array<char, kNumSystems> band{};
  Eigen::Vector3d p_base;
  std::vector<std::pair<GpsTime, Eigen::Vector3d>> gyro;
  std::optional<GpsTime> base_states_time;
  std::map<SatId, SatState> base_states;
  TdSlipDetector slips;
  NlosMap map;
  GlobalPoseGraph graph;
  ceres::HuberLoss huber{1.0};                   // Doppler
  std::unique_ptr<ceres::LossFunction> code_loss;  // DD code (options.code_loss)
  ceres::HuberLoss phase_huber{3.0};
  std::map<int, GpsTime> suspect_until;  // satellite index -> carrier unused until then
  std::map<int, GpsTime> code_suspect_until;  // satellite index -> code (and carrier) unused until then
  std::map<int, GpsTime> nlos_last_blocked;  // satellite index -> its last epoch judged NLOS
  std::map<int64_t, std::unique_ptr<FrameRec>> frames;
  std::unique_ptr<FrameRec> cur;
  struct Last {
    Amb* amb;
    GpsTime t;
    int64_t frame;
  };
  std::map<AmbKey, Last> last_amb;
  // (satellite index, frequency) of the last epoch's carrier masters: they stay masters while
  // usable (a new master would restart every chain of its group).
  std::set<std::pair<int, int>> carrier_masters;
  // Signals (satellite index x 4 + frequency) with a slip since the last keyframe: the
  // ambiguity chain links keyframe to keyframe, so a slip flagged at an epoch of a dropped
  // frame must still break the link of the next kept one.
  std::set<int> slipped_since_keyframe;
  Cn0Template cn0_template;
  // Every satellite's C/N0: the template before the NLOS map has keyframes (the map-clear one
  // has no sample then), and the fix gate's in 3dla (no map at all).
  Cn0Template cn0_provisional;
  std::vector<TdlaFrameOutput> outputs;
  struct PendingKeyframe {
    int64_t id;
    MapPose pose;
    std::vector<Eigen::Vector3d> points;
    std::vector<bool> top_ring;
    bool fixed = false;  // its GNSS solution was fixed (VsMap::kFixed)
  };
  NlosMap vs_map;  // VsMap::kFixed: the fixed keyframes only
  double top_beam_elevation_rad = -1e300;  // highest LiDAR beam seen so far (LiDAR frame)
  std::vector<PendingKeyframe> map_pending;
  bool map_poses_dirty = false;
  std::set<ceres::ResidualBlockId> vs_ids;
  lambda::LambdaOptions lambda_options;
  ColdFixGate cold_gate;

  static NlosMapOptions FixedMapOptions(const TdlaWindowOptions& opt) {
    NlosMapOptions m = opt.nlos;
    m.window_keyframes = opt.vs.fixed_map_keyframes;
    return m;
  }
  Impl(const TdlaWindowOptions& opt, const LocalFrame& f, const Eigen::Vector3d& l,
       const lidar::LidarExtrinsic& ex, std::vector<GnssEpochInput> ep, const EphemerisStore* e,
       const ObsHeader& rh, const ObsHeader& bh, const Eigen::Vector3d& pb,
       std::vector<std::pair<GpsTime, Eigen::Vector3d>> g)
      : o(opt), frame(f), lever(l), extrinsic(ex), epochs(std::move(ep)), eph(e), plan(rh, bh),
        p_base(pb), gyro(std::move(g)), slips(opt.slips), map(opt.nlos), graph(opt.graph, l),
        cn0_template(opt.nlos.cn0_template_percentile, opt.nlos.cn0_template_min_samples,
                     opt.nlos.cn0_template_non_decreasing),
        cn0_provisional(opt.nlos.cn0_template_percentile, opt.nlos.cn0_template_min_samples,
                        opt.nlos.cn0_template_non_decreasing),
        vs_map(FixedMapOptions(opt)),
        cold_gate(ColdFixOptions{opt.min_fix_ambiguities, opt.cold_fix_confirm_epochs,
                                 opt.cold_fix_max_adop_cycles, 0.15,
                                 opt.cold_fix_min_ambiguities, opt.cold_fix_recent_s}) {
    code_loss = lio::MakeRobustLoss(o.code_loss, 1.0);
    vs_extrinsic.q_body_lidar = Eigen::Quaterniond(ex.R_lidar_to_body).normalized();
    vs_extrinsic.t_body_lidar_m = ex.p_lidar_in_body_m;
    rtk.elevation_mask_deg = o.elevation_mask_deg;
    for (int s = 0; s < kNumSystems; ++s) band[s] = plan.Band(GnssSystem(s), 0);
    lambda_options.ratio.threshold = o.ratio_threshold;
  }

  Eigen::Vector3d Gyro(GpsTime t) const {
    if (gyro.empty()) return Eigen::Vector3d::Zero();
    auto it = std::lower_bound(gyro.begin(), gyro.end(), t,
                               [](const auto& a, GpsTime x) { return a.first < x; });
    if (it == gyro.end()) return gyro.back().second;
    return it->second;
  }

  // A receiver's C/N0 of the observation's signal (NaN when not reported).
  double Cn0Of(const ObsEpoch& receiver, const SdObservation& s) const {
    const SatObservation* so = receiver.Find(s.sat);
    const SignalObservation* sig = so ? so->FindBand(plan.Band(s.sat.system, s.frequency)) : nullptr;
    return sig && sig->has_cn0() ? sig->cn0_dbhz : std::nan("");
  }

  std::unique_ptr<Epoch> Prepare(const lio::WindowFrame& kf, const lio::WindowFrame& c,
                                 double* offset, const GnssEpochInput& in, TdlaStats* st);
  // A pair (s, w) without a chain of its own, w a new master: the last kept blocks of (s, m)
  // and (w, m) for an old master m (via_s null when s is m), both within max_link_gap_s;
  // via_w null when there are none.
  struct MasterChange {
    Amb* via_s = nullptr;
    Amb* via_w = nullptr;
    bool held = false;
    GpsTime chain_start;
  };
  MasterChange FindMasterChange(const AmbKey& key, GpsTime t) const;
  // An epoch with too few code pairs: its carriers on held chains stay (at least
  // o.hold_min_pairs of them: Epoch::held_only), everything else leaves.
  void KeepHeldCarriersOnly(Epoch* ep) const;
  // The map's (or the C/N0's) verdict on a satellite with the hold of nlos.flag_hold_s: true
  // when blocked now or within the hold of its last blocked epoch.
  bool HoldNlosFlag(SatId sat, bool blocked, GpsTime t);
  // A third or more of the DD codes beyond the innovation gate, at 3 epochs in a row, and a
  // consistent shift: the frame's map offset moves to what the codes say (code_reanchor.h),
  // its random walk from the previous frame is loosened to the jump and the ambiguity chains
  // restart (their constancy factors would pull the jump back).
  void ReanchorOnCode(const std::vector<DdCodeMeasurement>& codes, const lio::WindowFrame& kf,
                      const lio::WindowFrame& c, double* offset, const GnssEpochInput& in,
                      TdlaStats* st);
  static constexpr int kReanchorConfirmEpochs = 3;
  int reanchor_votes = 0;  // epochs in a row whose codes wanted (about) reanchor_target
  Eigen::Vector3d reanchor_target = Eigen::Vector3d::Zero();
  GpsTime reanchor_time;
  // A new frame record; its map offset starts at `offset0`.
  std::unique_ptr<FrameRec> NewFrame(const lio::WindowFrame& f, const std::array<double, 3>& offset0) {
    auto r = std::make_unique<FrameRec>();
    r->id = f.id;
    r->pose = f.pose;
    r->offset = offset0;
    r->out.time = f.t;
    r->out.frame_id = f.id;
    return r;
  }
  // The map offset's step sigma per ENU axis over dt_s and distance_m (map_offset_factor.h).
  Eigen::Vector3d OffsetStepSigma(double dt_s, double distance_m) const {
    const double h = MapOffsetStepSigmaM(o.map_offset_rw_m_per_sqrt_s, dt_s,
                                         o.map_offset_rw_m_per_sqrt_m, distance_m);
    const double u = MapOffsetStepSigmaM(
        o.map_offset_rw_m_per_sqrt_s, dt_s,
        o.map_offset_drift_rate ? o.drift_rw_up_m_per_sqrt_m : o.map_offset_rw_m_per_sqrt_m,
        distance_m);
    return {h, h, u};
  }
  // The step cost into frame b (its step sigma and distance): random walk or drift rate.
  ceres::CostFunction* OffsetStepCost(const FrameRec& b) const {
    if (!o.map_offset_drift_rate) return CreateMapOffsetRandomWalkFactor(b.step_sigma_m);
    return CreateMapOffsetDriftFactor(
        b.step_sigma_m, b.step_distance_m,
        MapOffsetRateStepSigma(o.map_offset_rate_rw_per_sqrt_m, b.step_distance_m), b.step_yaw_rad);
  }
  // The step factor from keyframe a's offset (and rate) to frame b's.
  Residual OffsetStep(FrameRec& a, FrameRec& b) const {
    Residual r;
    r.cost.reset(OffsetStepCost(b));
    if (o.map_offset_drift_rate) {
      r.blocks = {a.offset.data(), a.rate.data(), b.offset.data(), b.rate.data()};
    } else {
      r.blocks = {a.offset.data(), b.offset.data()};
    }
    return r;
  }
  // The antenna in the world frame (map pose + the frame's offset), alpha = 1.
  Eigen::Vector3d FrameAntennaWorld(const double* pose, const double* offset) const {
    EpochLink l1;
    l1.alpha = 1.0;
    l1.lever_arm_body_m = lever;
    return AntennaWorldEnu<double>(pose, pose, o.map_offset ? offset : nullptr, l1);
  }
  void Solved(ceres::Problem* problem, TdlaStats* st);
  // The virtual satellites take their planes from the NLOS map or its fixed-keyframe copy.
  bool VsOnNlosMap() const { return o.vs.map != VsMap::kLio && o.vs.vs_weight > 0; }
  bool VsOnFixedMap() const { return o.vs.map == VsMap::kFixed && o.vs.vs_weight > 0; }
};

}  // namespace canyon::tdla
