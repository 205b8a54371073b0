#include "estimator/tdla/tdla_window.h"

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
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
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
  DdCarrierMeasurement m;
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
  EpochLink link;
  SdEpoch sd;
  std::vector<TdSignal> td;
  std::vector<Residual> res;
  std::vector<RtkSatRecord> sats;
};

struct FrameRec {
  int64_t id = -1;
  double* pose = nullptr;
  std::array<double, 3> offset{0.0, 0.0, 0.0};  // map offset delta (ENU, m): world = map + delta
  std::vector<std::unique_ptr<Epoch>> epochs;
  std::vector<Residual> vs;
  std::vector<Residual> offset_res;  // random walk from the previous keyframe's delta, or prior
  std::vector<Residual> holds;       // fix-and-hold priors on this frame's ambiguity blocks
  std::vector<std::pair<Amb*, double>> fixed;  // the validated integers of the frame's epoch
  TdlaFrameOutput out;
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

bool Touches(const Residual& r, const std::set<const double*>& d) {
  for (const double* b : r.blocks) {
    if (d.count(b) != 0) return true;
  }
  return false;
}

}  // namespace

bool TdlaWindowOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& t) {
    if (why != nullptr) *why = t;
    return false;
  };
  if (!weights.IsValid(why) || !vs.IsValid(why) || !nlos.IsValid(why) || !slips.IsValid(why) ||
      !graph.IsValid(why)) {
    return false;
  }
  if (!(elevation_mask_deg >= 0 && elevation_mask_deg < 90)) return fail("elevation_mask_deg in [0, 90)");
  if (!(max_code_innovation_m > 0)) return fail("max_code_innovation_m must be > 0");
  if (!(max_link_gap_s > 0)) return fail("max_link_gap_s must be > 0");
  if (min_fix_ambiguities < 1) return fail("min_fix_ambiguities must be >= 1");
  if (!(ratio_threshold >= 1)) return fail("ratio_threshold must be >= 1");
  if (!(max_fixed_phase_residual_cycles > 0)) return fail("max_fixed_phase_residual_cycles must be > 0");
  if (graph_window_nodes < 0) return fail("graph_window_nodes must be >= 0");
  if (!(max_phase_residual_m > 0)) return fail("max_phase_residual_m must be > 0");
  if (!(carrier_suspect_s >= 0)) return fail("carrier_suspect_s must be >= 0");
  if (nlos_map_batch_keyframes < 1) return fail("nlos_map_batch_keyframes must be >= 1");
  if (!(map_offset_rw_m_per_sqrt_s >= 0)) return fail("map_offset_rw_m_per_sqrt_s must be >= 0");
  if (!(map_offset_rw_m_per_sqrt_m >= 0)) return fail("map_offset_rw_m_per_sqrt_m must be >= 0");
  if (!(map_offset_prior_sigma_m > 0)) return fail("map_offset_prior_sigma_m must be > 0");
  if (!(fix_max_cn0_deficit_db > 0)) return fail("fix_max_cn0_deficit_db must be > 0");
  if (!(hold_sigma_cycles >= 0)) return fail("hold_sigma_cycles must be >= 0");
  if (min_epoch_code_pairs < 0) return fail("min_epoch_code_pairs must be >= 0");
  if (!(min_success_rate >= 0 && min_success_rate < 1)) return fail("min_success_rate in [0, 1)");
  if (!(max_adop_cycles > 0)) return fail("max_adop_cycles must be > 0");
  if (!(min_lock_s >= 0)) return fail("min_lock_s must be >= 0");
  return true;
}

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
  ceres::HuberLoss huber{1.0};
  ceres::HuberLoss phase_huber{3.0};
  std::map<int, GpsTime> suspect_until;  // satellite index -> carrier unused until then
  std::map<int64_t, std::unique_ptr<FrameRec>> frames;
  std::unique_ptr<FrameRec> cur;
  struct Last {
    Amb* amb;
    GpsTime t;
    int64_t frame;
  };
  std::map<AmbKey, Last> last_amb;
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
  };
  double top_beam_elevation_rad = -1e300;  // highest LiDAR beam seen so far (LiDAR frame)
  std::vector<PendingKeyframe> map_pending;
  bool map_poses_dirty = false;
  std::set<ceres::ResidualBlockId> vs_ids;
  lambda::LambdaOptions lambda_options;

  Impl(const TdlaWindowOptions& opt, const LocalFrame& f, const Eigen::Vector3d& l,
       const lidar::LidarExtrinsic& ex, std::vector<GnssEpochInput> ep, const EphemerisStore* e,
       const ObsHeader& rh, const ObsHeader& bh, const Eigen::Vector3d& pb,
       std::vector<std::pair<GpsTime, Eigen::Vector3d>> g)
      : o(opt), frame(f), lever(l), extrinsic(ex), epochs(std::move(ep)), eph(e), plan(rh, bh),
        p_base(pb), gyro(std::move(g)), slips(opt.slips), map(opt.nlos), graph(opt.graph, l),
        cn0_template(opt.nlos.cn0_template_percentile, opt.nlos.cn0_template_min_samples,
                     opt.nlos.cn0_template_non_decreasing),
        cn0_provisional(opt.nlos.cn0_template_percentile, opt.nlos.cn0_template_min_samples,
                        opt.nlos.cn0_template_non_decreasing) {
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
  // The antenna in the world frame (map pose + the frame's offset), alpha = 1.
  Eigen::Vector3d FrameAntennaWorld(const double* pose, const double* offset) const {
    EpochLink l1;
    l1.alpha = 1.0;
    l1.lever_arm_body_m = lever;
    return AntennaWorldEnu<double>(pose, pose, o.map_offset ? offset : nullptr, l1);
  }
  void Solved(ceres::Problem* problem, TdlaStats* st);
};

TdlaWindow::TdlaWindow(const TdlaWindowOptions& options, const LocalFrame& frame,
                       const Eigen::Vector3d& lever_arm_body_m,
                       const lidar::LidarExtrinsic& extrinsic, std::vector<GnssEpochInput> epochs,
                       const EphemerisStore* eph, const ObsHeader& rover_header,
                       const ObsHeader& base_header, const Eigen::Vector3d& p_base_ecef_m,
                       std::vector<std::pair<GpsTime, Eigen::Vector3d>> gyro_radps)
    : impl_(std::make_unique<Impl>(options, frame, lever_arm_body_m, extrinsic, std::move(epochs),
                                   eph, rover_header, base_header, p_base_ecef_m,
                                   std::move(gyro_radps))) {}

TdlaWindow::~TdlaWindow() = default;

std::unique_ptr<Epoch> TdlaWindow::Impl::Prepare(const lio::WindowFrame& kf,
                                                 const lio::WindowFrame& c, double* offset,
                                                 const GnssEpochInput& in, TdlaStats* st) {
  ++st->epochs;
  if (in.base == nullptr) {
    ++st->epochs_without_base;
    return nullptr;
  }
  auto ep = std::make_unique<Epoch>();
  const std::map<SatId, SatState> rover_states = ComputeSatStates(*in.rover, *eph, band);
  if (!base_states_time || *base_states_time != in.base->time) {
    base_states = ComputeSatStates(*in.base, *eph, band);
    base_states_time = in.base->time;
  }
  ep->sd = BuildSdEpoch(*in.rover, *in.base, rover_states, base_states, p_base, plan, rtk);
  SdEpoch& e = ep->sd;
  const double span = c.t - kf.t;
  auto alpha_at = [&](GpsTime t) { return span > 0 ? std::clamp((t - kf.t) / span, 0.0, 1.0) : 1.0; };
  ep->link.lever_arm_body_m = lever;
  ep->link.R_enu_to_ecef = frame.R_enu_to_ecef();
  ep->link.origin_ecef_m = frame.origin_ecef();
  ep->link.alpha = alpha_at(in.rover->time);
  ep->pose_k = kf.pose;
  ep->pose_k1 = c.pose;
  ep->offset = o.map_offset ? offset : nullptr;
  Eigen::Vector3d p_enu = AntennaWorldEnu<double>(kf.pose, c.pose, ep->offset, ep->link);
  UpdateRover(frame.EnuToEcef(p_enu), rtk, &e);
  // Reception time = tag - receiver clock (median of code minus modelled range).
  std::vector<double> clk;
  for (size_t i = 0; i < e.obs.size(); ++i) {
    if (e.above_mask[i] && std::isfinite(e.obs[i].code_rover_m)) {
      clk.push_back((e.obs[i].code_rover_m - e.obs[i].range_rover_m) / kSpeedOfLight);
    }
  }
  const double dt_r = clk.size() >= 3 ? Median(clk) : 0.0;
  ep->t = in.rover->time.PlusSeconds(std::abs(dt_r) < 1e-2 ? -dt_r : 0.0);
  ep->link.alpha = alpha_at(ep->t);
  p_enu = AntennaWorldEnu<double>(kf.pose, c.pose, ep->offset, ep->link);
  const Eigen::Vector3d p_ecef = frame.EnuToEcef(p_enu);
  // The NLOS map's frame: the world (graph poses) when corrected, else the LIO's map.
  const Eigen::Vector3d p_map_enu =
      o.corrected_map ? p_enu : AntennaEnu<double>(kf.pose, c.pose, ep->link);
  UpdateRover(p_ecef, rtk, &e);
  const int n = static_cast<int>(e.obs.size());

  // Satellite records.
  std::map<SatId, size_t> rec;
  for (int i = 0; i < n; ++i) {
    if (rec.count(e.obs[i].sat) != 0) continue;
    rec[e.obs[i].sat] = ep->sats.size();
    RtkSatRecord r;
    r.sat = e.obs[i].sat;
    r.azimuth_deg = e.azimuth_rad[i] * kRadToDeg;
    r.elevation_deg = e.obs[i].elevation_rad * kRadToDeg;
    ep->sats.push_back(r);
  }
  // NLOS exclusion on the point-cloud map.
  auto t0 = Clock::now();
  std::vector<bool> nlos(n, false);
  {
    std::set<SatId> seen;
    for (int i = 0; i < n; ++i) {
      if (e.obs[i].elevation_rad > 0 && seen.insert(e.obs[i].sat).second) {
        cn0_provisional.Add(e.obs[i].elevation_rad, Cn0Of(*in.rover, e.obs[i]));
      }
    }
  }
  if (o.nlos_exclusion && map.NumKeyframes() == 0 && o.nlos.cn0_only_margin_db > 0) {
    // No map yet (the first keyframes): the C/N0 alone, against the provisional template.
    std::set<SatId> done;
    for (int i = 0; i < n; ++i) {
      const double el = e.obs[i].elevation_rad;
      const std::optional<double> los_cn0 = cn0_provisional.At(el);
      const double cn0 = Cn0Of(*in.rover, e.obs[i]);
      nlos[i] = el > 0 && los_cn0 && std::isfinite(cn0) && cn0 < *los_cn0 - o.nlos.cn0_only_margin_db;
      if (nlos[i] && done.insert(e.obs[i].sat).second) {
        ep->sats[rec[e.obs[i].sat]].nlos_flag = true;
        ++ep->nlos;
      }
    }
  }
  if (o.nlos_exclusion && map.NumKeyframes() > 0) {
    // Every tracked satellite is classified, also those below the elevation mask (flagged in
    // satellites.csv; the mask leaves them out of the solution anyway).
    std::map<SatId, bool> blocked;
    for (int i = 0; i < n; ++i) {
      if (!(e.obs[i].elevation_rad > 0)) continue;
      auto it = blocked.find(e.obs[i].sat);
      if (it == blocked.end()) {
        const double el = e.obs[i].elevation_rad;
        const LosClass c = map.Classify(p_map_enu, NlosMap::LosFromAzEl(e.azimuth_rad[i], el));
        const double cn0 = Cn0Of(*in.rover, e.obs[i]);
        bool b = c == LosClass::kBlocked;
        if (c == LosClass::kClear) cn0_template.Add(el, cn0);
        const std::optional<double> los_cn0 = cn0_template.At(el);
        const bool cn0_known = los_cn0 && std::isfinite(cn0);
        if (c == LosClass::kBlockedAboveMap) {
          // Above the LiDAR's view the wall is a guess: NLOS when the C/N0 is low too.
          b = !o.nlos.open_top_needs_low_cn0 || !cn0_known || cn0 < *los_cn0 - o.nlos.cn0_margin_db;
        } else if (c == LosClass::kClear && cn0_known && o.nlos.cn0_only_margin_db > 0) {
          // No map evidence (the blocking wall is outside the map): a C/N0 far below the
          // line-of-sight level still marks a reflected signal.
          b = cn0 < *los_cn0 - o.nlos.cn0_only_margin_db;
        }
        it = blocked.emplace(e.obs[i].sat, b).first;
        if (b) {
          ep->sats[rec[e.obs[i].sat]].nlos_flag = true;
          ++ep->nlos;
        }
      }
      nlos[i] = it->second;
    }
  }
  st->nlos_excluded += ep->nlos;
  st->nlos_s += Since(t0);
  // Cycle slips: LLI, and the triple difference on the predicted state (not in 3dla-cl).
  std::vector<bool> slip(n, false);
  std::vector<int> td_index(n, -1);
  for (int i = 0; i < n; ++i) {
    const SdObservation& s = e.obs[i];
    if (!s.has_phase()) continue;
    td_index[i] = static_cast<int>(ep->td.size());
    ep->td.push_back({s.sat.Index() * 2 + s.frequency, s.sd_phase_cycles(), s.wavelength_m,
                      s.range_rover_m - s.range_base_m, ((s.lli_rover | s.lli_base) & 1) != 0,
                      s.los_rover_ecef, !nlos[i]});
  }
  if (o.lidar_slip_detection) {
    const TdSlipResult r = slips.Detect(ep->t, ep->td);
    for (int i = 0; i < n; ++i) {
      if (td_index[i] >= 0) slip[i] = r.slip[td_index[i]];
    }
    ep->td_slips = r.num_td_slips;
    st->td_slips += r.num_td_slips;
    st->lli_slips += r.num_lli_slips;
  } else {
    for (int i = 0; i < n; ++i) {
      if (td_index[i] >= 0) slip[i] = ep->td[td_index[i]].lli_slip;
    }
  }
  for (int i = 0; i < n; ++i) {
    ep->slips += slip[i] ? 1 : 0;
    const int key = e.obs[i].sat.Index() * 4 + e.obs[i].frequency;
    if (slipped_since_keyframe.count(key) != 0) slip[i] = true;
    if (slip[i]) slipped_since_keyframe.insert(key);
  }
  std::vector<bool> usable_code(n), usable_phase(n);
  for (int i = 0; i < n; ++i) {
    const SdObservation& s = e.obs[i];
    usable_code[i] = e.above_mask[i] && s.has_code() && !nlos[i] && !e.Excluded(i);
    auto sus = suspect_until.find(s.sat.Index());
    usable_phase[i] = usable_code[i] && s.has_phase() &&
                      (sus == suspect_until.end() || ep->t > sus->second);
  }
  // Per observation: DD satellite data and the SD code variance (C/N0 and elevation).
  std::vector<DdSatellite> dsat(n);
  std::vector<double> var_sd(n, 1.0);
  std::vector<ReceiverSignal> rover_sig(n);
  for (int i = 0; i < n; ++i) {
    const SdObservation& s = e.obs[i];
    const RangeModel m = ModelRange(e.rover_sat[i], p_ecef, ep->t);
    dsat[i].sat_ecef_m = e.rover_sat[i].pos_ecef_m;
    dsat[i].rover_range_correction_m = s.range_rover_m - m.geometric_m;
    dsat[i].base_range_m = s.range_base_m;
    rover_sig[i] = {s.elevation_rad, Cn0Of(*in.rover, s)};
    var_sd[i] = SdCodeVarianceM2(o.weights, rover_sig[i], {e.base_elevation_rad[i], Cn0Of(*in.base, s)});
  }
  auto mark_used = [&](int i) { ep->sats[rec[e.obs[i].sat]].used = true; };
  // DD code.
  for (const DdPair& p : FormDdPairs(e.obs, usable_code, rtk.qzss_with_gps)) {
    const SdObservation& s = e.obs[p.sat];
    const SdObservation& w = e.obs[p.master];
    DdCodeMeasurement m;
    m.link = ep->link;
    m.s = dsat[p.sat];
    m.w = dsat[p.master];
    m.dd_code_m = s.sd_code_m() - w.sd_code_m();
    m.sigma_m = DdFactorSigmas(o.weights, var_sd[p.sat], var_sd[p.master], 1.0).code_m;
    const double v = DdCodeResidual(m, kf.pose, c.pose, ep->offset) * m.sigma_m;
    if (!std::isfinite(v) || std::abs(v) > o.max_code_innovation_m) {
      ++st->code_gated;
      continue;
    }
    Residual r;
    if (ep->offset != nullptr) {
      r.cost.reset(CreateDdCodeFactorWithOffset(m));
      r.blocks = {kf.pose, c.pose, ep->offset};
    } else {
      r.cost.reset(CreateDdCodeFactor(m));
      r.blocks = {kf.pose, c.pose};
    }
    r.loss = &huber;
    ep->res.push_back(std::move(r));
    ep->real_information += 1.0 / (m.sigma_m * m.sigma_m);
    ++ep->code_pairs;
    mark_used(p.sat);
    mark_used(p.master);
  }
  // DD carrier with one ambiguity block per pair, linked to the previous kept epoch.
  for (const DdPair& p : FormDdPairs(e.obs, usable_phase, rtk.qzss_with_gps)) {
    const SdObservation& s = e.obs[p.sat];
    const SdObservation& w = e.obs[p.master];
    if (std::abs(s.wavelength_m - w.wavelength_m) > 1e-9) continue;
    auto a = std::make_unique<Amb>();
    a->key = {s.sat.Index(), w.sat.Index(), s.frequency};
    for (int i : {p.sat, p.master}) {
      // With NLOS exclusion the map-clear template only (the provisional one, of every
      // satellite, sits lower); without it (3dla) there is no map: every satellite's.
      const std::optional<double> los_cn0 =
          (o.nlos_exclusion ? cn0_template : cn0_provisional).At(e.obs[i].elevation_rad);
      const double cn0 = Cn0Of(*in.rover, e.obs[i]);
      if (!std::isfinite(cn0)) continue;  // not reported: no evidence either way
      // Before any template (the first epochs) a signal cannot be judged: not fixed yet.
      a->cn0_deficit_db = std::max(a->cn0_deficit_db,
                                   los_cn0 ? *los_cn0 - cn0 : std::numeric_limits<double>::infinity());
    }
    a->sat_obs = p.sat;
    a->master_obs = p.master;
    DdCarrierMeasurement& m = a->m;
    m.link = ep->link;
    m.s = dsat[p.sat];
    m.w = dsat[p.master];
    m.dd_phase_cycles = s.sd_phase_cycles() - w.sd_phase_cycles();
    m.wavelength_m = s.wavelength_m;
    const DdSigmas sig = DdFactorSigmas(o.weights, var_sd[p.sat], var_sd[p.master], s.wavelength_m);
    m.sigma_m = sig.phase_m;
    auto last = last_amb.find(a->key);
    const bool link = last != last_amb.end() && ep->t - last->second.t <= o.max_link_gap_s &&
                      !slip[p.sat] && !slip[p.master];
    a->value = link ? last->second.amb->value : DdCarrierAmbiguityAt(m, kf.pose, c.pose, ep->offset);
    Residual r;
    if (ep->offset != nullptr) {
      r.cost.reset(CreateDdCarrierFactorWithOffset(m));
      r.blocks = {kf.pose, c.pose, ep->offset, &a->value};
    } else {
      r.cost.reset(CreateDdCarrierFactor(m));
      r.blocks = {kf.pose, c.pose, &a->value};
    }
    r.loss = &phase_huber;
    a->res_index = static_cast<int>(ep->res.size());
    ep->res.push_back(std::move(r));
    a->chain_start = link ? last->second.amb->chain_start : ep->t;
    if (link) {
      a->linked_to = last->second.amb;
      Residual l;
      l.loss = &phase_huber;
      l.cost.reset(CreateAmbiguityFactor(sig.ambiguity_cycles));
      l.blocks = {&a->value, &last->second.amb->value};
      ep->res.push_back(std::move(l));
    }
    ep->real_information += 1.0 / (m.sigma_m * m.sigma_m);
    RtkSatRecord& rs = ep->sats[rec[s.sat]];
    rs.master[s.frequency] = w.sat;
    rs.signal[s.frequency] = e.carrier_code[p.sat];
    RtkSatRecord& rw = ep->sats[rec[w.sat]];
    rw.master[s.frequency] = w.sat;
    rw.signal[s.frequency] = e.carrier_code[p.master];
    mark_used(p.sat);
    mark_used(p.master);
    ep->ambs.push_back(std::move(a));
  }
  // Doppler with one clock drift block.
  if (o.use_doppler) {
    const Eigen::Map<const Eigen::Vector3d> v_k1(c.speed_bias), bg(c.speed_bias + 6);
    const Eigen::Vector3d v_ecef = frame.R_enu_to_ecef() * v_k1;
    const Eigen::Vector3d omega = Gyro(ep->t) - bg;
    std::vector<double> drift0;
    std::vector<DopplerMeasurement> ms;
    for (int i = 0; i < n; ++i) {
      const SdObservation& s = e.obs[i];
      if (!usable_code[i] || !std::isfinite(s.doppler_rover_hz) || s.wavelength_m <= 0) continue;
      DopplerMeasurement m;
      m.link = ep->link;
      m.sat_ecef_m = e.rover_sat[i].pos_ecef_m;
      m.sat_vel_ecef_mps = e.rover_sat[i].vel_ecef_mps;
      m.sat_clock_drift_s_per_s = e.rover_sat[i].clock_drift_s_per_s;
      m.omega_body_radps = omega;
      m.doppler_hz = s.doppler_rover_hz;
      m.wavelength_m = s.wavelength_m;
      m.sigma_mps = DopplerSigmaMps(o.weights, rover_sig[i]);
      const Eigen::Vector3d u = (m.sat_ecef_m - p_ecef).normalized();
      drift0.push_back(-m.wavelength_m * m.doppler_hz - u.dot(m.sat_vel_ecef_mps - v_ecef) +
                       kSpeedOfLight * m.sat_clock_drift_s_per_s);
      ms.push_back(m);
    }
    if (!ms.empty()) {
      ep->has_drift = true;
      ep->drift = Median(drift0);
      // Gate gross Doppler outliers against the prediction (10 sigma, at least 5 m/s).
      for (size_t k = 0; k < ms.size(); ++k) {
        if (std::abs(drift0[k] - ep->drift) > std::max(5.0, 10.0 * ms[k].sigma_mps)) continue;
        Residual r;
        r.cost.reset(CreateDopplerFactor(ms[k]));
        r.loss = &huber;
        r.blocks = {kf.pose, c.pose, kf.speed_bias, c.speed_bias, &ep->drift};
        ep->res.push_back(std::move(r));
      }
    }
  }
  if (ep->code_pairs < o.min_epoch_code_pairs) {
    // Too few satellites to see an outlier among them: with the map offset free to follow
    // them, one reflected code would move the solution. The epoch is left to the LIO.
    ep->res.clear();
    ep->ambs.clear();
    ep->has_drift = false;
    ep->real_information = 0.0;
    for (RtkSatRecord& r : ep->sats) r.used = false;
  }
  if (ep->code_pairs < 3) ++st->epochs_few_sats;
  ++st->epochs_attached;
  return ep;
}

void TdlaWindow::BeginFrame(const std::vector<lio::WindowFrame>& window,
                            const lio::WindowFrame& current) {
  Impl& m = *impl_;
  const auto t0 = Clock::now();
  if (window.empty()) {
    m.cur = m.NewFrame(current, {0.0, 0.0, 0.0});
    return;
  }
  const lio::WindowFrame& kf = window.back();
  auto prev = m.frames.find(kf.id);
  m.cur = m.NewFrame(current, prev != m.frames.end() ? prev->second->offset : std::array<double, 3>{});
  if (m.o.map_offset && prev != m.frames.end()) {
    Residual r;
    const double distance_m = (Eigen::Map<const Eigen::Vector3d>(current.pose) -
                               Eigen::Map<const Eigen::Vector3d>(kf.pose)).norm();
    r.cost.reset(CreateMapOffsetRandomWalkFactor(
        MapOffsetStepSigmaM(m.o.map_offset_rw_m_per_sqrt_s, current.t - kf.t,
                            m.o.map_offset_rw_m_per_sqrt_m, distance_m)));
    r.blocks = {prev->second->offset.data(), m.cur->offset.data()};
    m.cur->offset_res.push_back(std::move(r));
  }
  while (m.next_epoch < m.epochs.size() &&
         m.epochs[m.next_epoch].rover->time - current.t <= kEpochToleranceS) {
    const GnssEpochInput& in = m.epochs[m.next_epoch++];
    if (in.rover->time - kf.t < -kEpochToleranceS) {
      // Before the window (only the epochs that precede the first LiDAR frame): no GNSS factor,
      // but a solution, the keyframe's antenna carried back by its velocity (availability).
      TdlaFrameOutput early;
      early.time = in.rover->time;
      early.p_antenna_enu_m = m.FrameAntennaWorld(kf.pose, prev != m.frames.end() ? prev->second->offset.data() : nullptr) -
                              Eigen::Map<const Eigen::Vector3d>(kf.speed_bias) * (kf.t - in.rover->time);
      m.outputs.push_back(std::move(early));
      continue;
    }
    auto ep = m.Prepare(kf, current, m.cur->offset.data(), in, &stats_);
    if (ep) m.cur->epochs.push_back(std::move(ep));
  }
  stats_.gnss_prep_s += Since(t0) ;
}

void TdlaWindow::OnLidarMatches(const lio::WindowFrame& current,
                                const std::vector<lidar::PointToPlaneObservation>& obs) {
  Impl& m = *impl_;
  if (!m.cur || m.cur->id != current.id) return;
  const auto t0 = Clock::now();
  m.cur->vs.clear();
  if (m.o.vs.vs_weight <= 0 || obs.empty()) return;
  double info = 0.0;
  for (const auto& ep : m.cur->epochs) info += ep->real_information;
  const std::vector<int> pick = SelectVirtualSatellites(
      static_cast<int>(obs.size()), m.o.vs.points_per_keyframe,
      m.o.vs.seed ^ (static_cast<uint64_t>(current.id) * 0x9E3779B97F4A7C15ULL));
  const double w = VsBalanceWeight({info, static_cast<int>(pick.size()), m.o.vs.sigma_m, m.o.vs.vs_weight});
  for (int i : pick) {
    VirtualSatellite v;
    v.p_lidar_m = obs[i].p_lidar_m;
    v.p_a_enu_m = obs[i].p_a_enu_m;
    v.n_enu = obs[i].n_enu;
    Residual r;
    r.cost.reset(CreateVirtualSatelliteFactor(v, m.vs_extrinsic, m.o.vs.sigma_m, w));
    r.loss = &m.huber;  // moving vehicles and wrong correspondences
    r.blocks = {current.pose};
    r.vs = true;
    m.cur->vs.push_back(std::move(r));
  }
  stats_.vs_s += Since(t0);
}

void TdlaWindow::AddToProblem(ceres::Problem* problem, const std::vector<lio::WindowFrame>&) {
  Impl& m = *impl_;
  m.vs_ids.clear();
  auto add = [&](Residual& r) {
    for (double* b : r.blocks) {
      if (!problem->HasParameterBlock(b)) return;
    }
    ceres::ResidualBlockId id = problem->AddResidualBlock(
        r.cost.get(), const_cast<ceres::LossFunction*>(r.loss), r.blocks);
    r.id = id;
    if (r.vs) m.vs_ids.insert(id);
  };
  auto add_frame = [&](FrameRec& f) {
    if (m.o.map_offset) problem->AddParameterBlock(f.offset.data(), 3);
    for (Residual& r : f.offset_res) add(r);
    for (auto& ep : f.epochs) {
      for (auto& a : ep->ambs) problem->AddParameterBlock(&a->value, 1);
      if (ep->has_drift) problem->AddParameterBlock(&ep->drift, 1);
      for (Residual& r : ep->res) add(r);
    }
    for (Residual& r : f.holds) add(r);
    for (Residual& r : f.vs) add(r);
  };
  for (auto& [id, f] : m.frames) add_frame(*f);
  if (m.cur) add_frame(*m.cur);
}

void TdlaWindow::Impl::Solved(ceres::Problem* problem, TdlaStats* st) {
  TdlaFrameOutput& out = cur->out;
  Epoch* ep = cur->epochs.empty() ? nullptr : cur->epochs.back().get();
  // Frame antenna from the solved pose (the frame's own time: alpha = 1).
  out.p_antenna_enu_m = FrameAntennaWorld(cur->pose, cur->offset.data());
  out.quality = RtkQuality::kSingle;
  if (ep == nullptr) return;
  out.has_gnss = true;
  out.sats = ep->sats;
  out.num_nlos = ep->nlos;
  out.num_slips = ep->slips;
  out.num_td_slips = ep->td_slips;
  out.num_ambiguities = static_cast<int>(ep->ambs.size());
  std::set<int> carrier_sats;
  for (const auto& a : ep->ambs) {
    carrier_sats.insert(a->sat_obs);
    carrier_sats.insert(a->master_obs);
  }
  out.num_sats = static_cast<int>(carrier_sats.size());
  if (ep->code_pairs < 3 && ep->ambs.size() < 3) return;  // too little GNSS: the LIO's pose
  out.quality = RtkQuality::kFloat;
  // Post-fit DD carrier residuals: a pair above the threshold is an outlier (an undetected
  // NLOS or slip); its satellite (or the master, when most of its pairs are bad) loses its
  // carrier for carrier_suspect_s, and the pair is left out of the fix.
  {
    std::map<int, int> bad_per_master, pairs_per_master;
    for (auto& a : ep->ambs) {
      const Residual& r = ep->res[a->res_index];
      double rr = 0.0;
      if (r.id == nullptr || !problem->EvaluateResidualBlock(r.id, false, nullptr, &rr, nullptr)) continue;
      a->outlier = std::abs(rr * a->m.sigma_m) > o.max_phase_residual_m;
      ++pairs_per_master[a->master_obs];
      if (a->outlier) ++bad_per_master[a->master_obs];
    }
    for (auto& a : ep->ambs) {
      if (!a->outlier) continue;
      ++st->phase_outliers;
      const bool master_bad = 2 * bad_per_master[a->master_obs] > pairs_per_master[a->master_obs];
      const SatId bad = ep->sd.obs[master_bad ? a->master_obs : a->sat_obs].sat;
      suspect_until[bad.Index()] = ep->t.PlusSeconds(o.carrier_suspect_s);
    }
  }
  // Information of the window (all blocks, tangent space).
  std::vector<double*> blocks;
  problem->GetParameterBlocks(&blocks);
  Result<WindowInformation> wi = ComputeInformation(problem, blocks, {});
  if (!wi) return;
  std::map<const double*, int> col;
  for (size_t k = 0; k < blocks.size(); ++k) col[blocks[k]] = wi->block_offset[k];
  const int pcol = col.count(cur->pose) ? col[cur->pose] : -1;
  const int ocol = o.map_offset && col.count(cur->offset.data()) ? col[cur->offset.data()] : -1;
  const Eigen::MatrixXd& H = wi->H;
  // Position covariance of the frame: of its world position, translation (+ map offset).
  if (pcol >= 0) {
    Eigen::LDLT<Eigen::MatrixXd> ldlt(H);
    if (ldlt.info() == Eigen::Success) {
      Eigen::MatrixXd E = Eigen::MatrixXd::Zero(H.rows(), 3);
      for (int k = 0; k < 3; ++k) {
        E(pcol + k, k) = 1.0;
        if (ocol >= 0) E(ocol + k, k) = 1.0;
      }
      const Eigen::MatrixXd C = E.transpose() * ldlt.solve(E);
      for (int k = 0; k < 3; ++k) out.sigma_enu_m(k) = std::sqrt(std::max(0.0, C(k, k)));
    }
  }
  if (!out.sigma_enu_m.allFinite() || out.sigma_enu_m.maxCoeff() <= 0) out.sigma_enu_m.setConstant(1.0);
  std::vector<Amb*> fixable;
  for (auto& am : ep->ambs) {
    // Partial fixing: a pair with a weak signal (an NLOS the map missed has its excess path in
    // the float ambiguity) stays float, and so does a chain just (re)started (a slip, a new
    // satellite, a reflection switching on) until it is min_lock_s old (RTKLIB's minimum lock
    // count, in seconds).
    if (!am->outlier && am->cn0_deficit_db <= o.fix_max_cn0_deficit_db &&
        ep->t - am->chain_start >= o.min_lock_s) {
      fixable.push_back(am.get());
    }
  }
  if (static_cast<int>(fixable.size()) < o.min_fix_ambiguities) return;
  std::vector<int> amb_cols;
  Eigen::VectorXd a(static_cast<int>(fixable.size()));
  for (size_t k = 0; k < fixable.size(); ++k) {
    amb_cols.push_back(col[&fixable[k]->value]);
    a(static_cast<int>(k)) = fixable[k]->value;
  }
  ++st->fix_attempts;
  Result<WindowFix> fix = FixWindowAmbiguities(H, amb_cols, a, lambda_options, o.min_fix_ambiguities);
  if (!fix) return;
  out.ratio = fix->ratio;
  out.adop_cycles = fix->adop_cycles;
  // ADOP without the virtual satellites.
  {
    std::vector<ceres::ResidualBlockId> all, non_vs;
    problem->GetResidualBlocks(&all);
    for (auto id : all) {
      if (vs_ids.count(id) == 0) non_vs.push_back(id);
    }
    if (non_vs.size() < all.size()) {
      Result<WindowInformation> w2 = ComputeInformation(problem, blocks, non_vs);
      if (w2) {
        Result<Eigen::MatrixXd> Q = AmbiguityCovariance(w2->H, amb_cols);
        if (Q) {
          Result<double> ad = AdopOf(*Q);
          if (ad) out.adop_no_vs_cycles = *ad;
        }
      }
    } else {
      out.adop_no_vs_cycles = out.adop_cycles;
    }
  }
  // The ratio test alone passes weak models (few ambiguities, ADOP near a cycle after an
  // outage): a fix also needs the ADOP below max_adop_cycles and the bootstrapped success rate
  // (Teunissen 1998) at least min_success_rate.
  if (fix->fixed && (fix->success_rate_bootstrap < o.min_success_rate ||
                     fix->adop_cycles > o.max_adop_cycles)) {
    ++st->fixes_rejected;
    return;
  }
  if (!fix->fixed || pcol < 0) return;
  // The fixed solution: the frame's and the keyframe's positions conditioned on the integers;
  // rejected when a DD carrier residual stays above the threshold.
  std::map<int, int> xpos;
  for (size_t k = 0; k < fix->x_columns.size(); ++k) xpos[fix->x_columns[k]] = static_cast<int>(k);
  auto shifted = [&](const double* pose) {
    std::array<double, 7> p;
    std::copy(pose, pose + 7, p.begin());
    auto it = col.find(pose);
    if (it != col.end()) {
      for (int k = 0; k < 3; ++k) p[k] += fix->dx(xpos[it->second + k]);
    }
    return p;
  };
  const std::array<double, 7> pk = shifted(ep->pose_k), pc = shifted(cur->pose);
  std::array<double, 3> off = cur->offset;
  if (ocol >= 0) {
    for (int k = 0; k < 3; ++k) off[k] += fix->dx(xpos[ocol + k]);
  }
  const double* offp = ep->offset != nullptr ? off.data() : nullptr;
  double worst = 0.0;
  for (size_t k = 0; k < fixable.size(); ++k) {
    const Amb& am = *fixable[k];
    const double r = DdCarrierResidual(am.m, pk.data(), pc.data(),
                                       static_cast<double>(fix->integers(static_cast<int>(k))), offp);
    worst = std::max(worst, std::abs(r * am.m.sigma_m / am.m.wavelength_m));
  }
  if (!(worst <= o.max_fixed_phase_residual_cycles)) {
    ++st->fixes_rejected;
    return;
  }
  ++st->fixes;
  out.quality = RtkQuality::kFix;
  for (size_t k = 0; k < fixable.size(); ++k) {
    cur->fixed.emplace_back(fixable[k], static_cast<double>(fix->integers(static_cast<int>(k))));
  }
  out.p_antenna_enu_m = FrameAntennaWorld(pc.data(), off.data());
  std::map<SatId, size_t> rec;
  for (size_t k = 0; k < out.sats.size(); ++k) rec[out.sats[k].sat] = k;
  for (size_t k = 0; k < fixable.size(); ++k) {
    const Amb& am = *fixable[k];
    const SdObservation& s = ep->sd.obs[am.sat_obs];
    const SdObservation& w = ep->sd.obs[am.master_obs];
    out.sats[rec[s.sat]].fixed_ambiguity[s.frequency] = fix->integers(static_cast<int>(k));
    out.sats[rec[w.sat]].fixed_ambiguity[s.frequency] = 0;
  }
}

void TdlaWindow::AfterSolve(ceres::Problem* problem, const std::vector<lio::WindowFrame>&,
                            bool final_round) {
  Impl& m = *impl_;
  if (!final_round || !m.cur) return;
  const auto t0 = Clock::now();
  m.Solved(problem, &stats_);
  // The triple difference of the next epoch refers to the solved position.
  if (!m.cur->epochs.empty() && m.o.lidar_slip_detection) {
    Epoch& ep = *m.cur->epochs.back();
    const Eigen::Vector3d p =
        m.frame.EnuToEcef(AntennaWorldEnu<double>(ep.pose_k, ep.pose_k1, ep.offset, ep.link));
    size_t j = 0;
    for (size_t i = 0; i < ep.sd.obs.size() && j < ep.td.size(); ++i) {
      const SdObservation& s = ep.sd.obs[i];
      if (!s.has_phase()) continue;
      ep.td[j++].sd_range_m = ModelRange(ep.sd.rover_sat[i], p, ep.t).range_m - s.range_base_m;
    }
    m.slips.UpdateRanges(ep.t, ep.td);
  }
  stats_.ambiguity_s += Since(t0);
}

void TdlaWindow::EndFrame(const lio::WindowFrame& current, bool keyframe,
                          const std::vector<Eigen::Vector3d>& points_lidar) {
  Impl& m = *impl_;
  if (!m.cur || m.cur->id != current.id) {  // the first frame: no solve, no GNSS
    m.cur = m.NewFrame(current, {0.0, 0.0, 0.0});
    m.cur->out.p_antenna_enu_m = m.FrameAntennaWorld(current.pose, m.cur->offset.data());
    if (m.o.map_offset) {  // the initial pose's uncertainty in the world frame
      Residual r;
      r.cost.reset(CreateMapOffsetPriorFactor(Eigen::Vector3d::Zero(), m.o.map_offset_prior_sigma_m));
      r.blocks = {m.cur->offset.data()};
      m.cur->offset_res.push_back(std::move(r));
    }
  }
  TdlaFrameOutput& out = m.cur->out;
  out.keyframe = keyframe;
  // Fix and hold: the validated integers become priors on the ambiguity blocks that stay in
  // the window: this keyframe's own, or (a dropped frame) the linked blocks of the last one.
  if (m.o.hold_sigma_cycles > 0) {
    for (auto& [a, n] : m.cur->fixed) {
      Amb* target = keyframe ? a : a->linked_to;
      if (target == nullptr || target->held) continue;
      FrameRec* owner = keyframe ? m.cur.get() : nullptr;
      if (!keyframe) {  // the linked block is the pair's last kept one, in that keyframe
        auto last = m.last_amb.find(a->key);
        auto f = last != m.last_amb.end() && last->second.amb == target
                     ? m.frames.find(last->second.frame) : m.frames.end();
        if (f != m.frames.end()) owner = f->second.get();
      }
      if (owner == nullptr) continue;
      Residual r;
      r.cost.reset(CreateAmbiguityHoldFactor(n, m.o.hold_sigma_cycles));
      r.blocks = {&target->value};
      owner->holds.push_back(std::move(r));
      target->held = true;
    }
  }
  if (keyframe) {
    m.slipped_since_keyframe.clear();
    for (auto& ep : m.cur->epochs) {
      for (auto& a : ep->ambs) m.last_amb[a->key] = {a.get(), ep->t, current.id};
    }
    MapPose pose;
    pose.p_enu_m = Eigen::Map<const Eigen::Vector3d>(current.pose);
    pose.q_enu_body = Eigen::Quaterniond(current.pose[6], current.pose[3], current.pose[4],
                                         current.pose[5]).normalized();
    auto t0 = Clock::now();
    if (!points_lidar.empty() && m.o.nlos_exclusion) {
      const Eigen::Isometry3d T = m.extrinsic.T_body_lidar();
      std::vector<Eigen::Vector3d> body;
      std::vector<double> elevation;
      body.reserve(points_lidar.size());
      elevation.reserve(points_lidar.size());
      for (const auto& p : points_lidar) {
        body.push_back(T * p);
        elevation.push_back(std::atan2(p.z(), std::hypot(p.x(), p.y())));
      }
      // The highest beam's elevation: the running maximum of the sweeps' 99.5th percentile
      // (robust to the few near points the deskewing moves above it).
      std::vector<double> finite;
      for (double v : elevation) {
        if (std::isfinite(v)) finite.push_back(v);
      }
      if (finite.size() >= 200) {
        const auto q = finite.begin() + static_cast<long>(finite.size() * 995 / 1000);
        std::nth_element(finite.begin(), q, finite.end());
        m.top_beam_elevation_rad = std::max(m.top_beam_elevation_rad, *q);
      }
      // Top-ring points: within the tolerance of the highest beam elevation seen so far.
      const double top_min = m.top_beam_elevation_rad - m.o.nlos.top_ring_tolerance_deg * kDegToRad;
      std::vector<bool> top(elevation.size());
      for (size_t i = 0; i < elevation.size(); ++i) top[i] = elevation[i] >= top_min;
      m.map_pending.push_back({current.id, pose, std::move(body), std::move(top)});
      // The map is re-indexed when keyframes are added: in batches (a rebuild per keyframe
      // would dominate the run time); with the corrected map the held poses follow the graph.
      if (static_cast<int>(m.map_pending.size()) >= m.o.nlos_map_batch_keyframes) {
        for (auto& k : m.map_pending) m.map.AddKeyframe(k.id, k.pose, k.points, k.top_ring);
        m.map_pending.clear();
        m.map_poses_dirty = m.o.corrected_map;
      }
    }
    stats_.nlos_s += Since(t0);
    // Global pose graph: the LIO pose with the fixed / float antenna as a prior.
    t0 = Clock::now();
    // The graph's node starts at the window's world pose (map pose + map offset): its relative
    // edges then carry the LIO motion and the offset's slow change, its priors agree with it.
    MapPose world = pose;
    if (m.o.map_offset) world.p_enu_m += Eigen::Map<const Eigen::Vector3d>(m.cur->offset.data());
    m.graph.AddKeyframe(current.id, world);
    bool prior = false;
    if (out.quality == RtkQuality::kFix) {
      prior = m.graph.AddGnssPrior(current.id, out.p_antenna_enu_m,
                                   Eigen::Vector3d::Constant(m.o.graph.fixed_sigma_m));
    } else if (out.quality == RtkQuality::kFloat) {
      prior = m.graph.AddGnssPrior(current.id, out.p_antenna_enu_m,
                                   out.sigma_enu_m.cwiseMax(m.o.graph.float_sigma_floor_m));
    }
    if (prior) {
      if (m.graph.Optimize().ok()) ++stats_.graph_optimisations;

    }
    auto it = m.graph.poses().find(current.id);
    if (it != m.graph.poses().end() && m.graph.NumPriors() > 0 && out.quality != RtkQuality::kFix) {
      out.p_antenna_enu_m = it->second.p_enu_m + it->second.q_enu_body * m.lever;
    }
    if (m.map_poses_dirty) {
      std::map<int64_t, MapPose> held;
      auto gp = m.graph.poses().lower_bound(m.map.FirstId());
      for (; gp != m.graph.poses().end(); ++gp) held.insert(*gp);
      m.map.UpdatePoses(held);
      m.map_poses_dirty = false;
    }
    stats_.pose_graph_s += Since(t0);
    m.outputs.push_back(out);
    m.frames[current.id] = std::move(m.cur);
  } else {
    m.outputs.push_back(out);
    m.cur.reset();
  }
}

void TdlaWindow::Marginalize(const lio::WindowFrame& oldest, lio::MarginalizationInfo* info,
                             std::vector<const double*>* drop) {
  Impl& m = *impl_;
  std::set<const double*> d(drop->begin(), drop->end());
  auto it = m.frames.find(oldest.id);
  if (it != m.frames.end()) {
    if (m.o.map_offset) {
      d.insert(it->second->offset.data());
      drop->push_back(it->second->offset.data());
    }
    for (auto& ep : it->second->epochs) {
      for (auto& a : ep->ambs) {
        d.insert(&a->value);
        drop->push_back(&a->value);
      }
      if (ep->has_drift) {
        d.insert(&ep->drift);
        drop->push_back(&ep->drift);
      }
    }
  }
  auto hand = [&](Residual& r) {
    if (!Touches(r, d)) return;
    info->AddFactor(r.cost.get(), r.loss, r.blocks);
    r.pending = true;
  };
  for (auto& [id, f] : m.frames) {
    for (auto& ep : f->epochs) {
      for (Residual& r : ep->res) hand(r);
    }
    for (std::vector<Residual>* list : {&f->vs, &f->offset_res, &f->holds}) {
      for (Residual& r : *list) hand(r);
    }
  }
}

void TdlaWindow::OnMarginalized(const lio::WindowFrame& oldest, bool ok) {
  Impl& m = *impl_;
  // Handed residuals leave with the marginalisation, or stay when it failed.
  auto settle = [ok](std::vector<Residual>& list) {
    if (ok) std::erase_if(list, [](const Residual& r) { return r.pending; });
    for (Residual& r : list) r.pending = false;
  };
  for (auto& [id, f] : m.frames) {
    for (auto& ep : f->epochs) settle(ep->res);
    for (std::vector<Residual>* list : {&f->vs, &f->offset_res, &f->holds}) settle(*list);
  }
  if (!ok) return;
  std::erase_if(m.last_amb, [&](const auto& kv) { return kv.second.frame == oldest.id; });
  m.frames.erase(oldest.id);
}

std::vector<TdlaFrameOutput> TdlaWindow::TakeOutputs() {
  std::vector<TdlaFrameOutput> v;
  v.swap(impl_->outputs);
  return v;
}

}  // namespace canyon::tdla
