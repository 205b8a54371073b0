#include "estimator/tdla/tdla_window.h"

#include "estimator/tdla/tdla_window_impl.h"

namespace canyon::tdla {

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
  if (!(link_jump_gate_m >= 0)) return fail("link_jump_gate_m must be >= 0 (0 = off)");
  if (!(link_jump_gate_mps >= 0)) return fail("link_jump_gate_mps must be >= 0");
  if (min_fix_ambiguities < 1) return fail("min_fix_ambiguities must be >= 1");
  if (!(ratio_threshold >= 1)) return fail("ratio_threshold must be >= 1");
  if (!(max_fixed_phase_residual_cycles > 0)) return fail("max_fixed_phase_residual_cycles must be > 0");
  if (graph_window_nodes < 0) return fail("graph_window_nodes must be >= 0");
  if (!(max_phase_residual_m > 0)) return fail("max_phase_residual_m must be > 0");
  if (!(carrier_suspect_s >= 0)) return fail("carrier_suspect_s must be >= 0");
  if (!(max_code_residual_sigma >= 0)) return fail("max_code_residual_sigma must be >= 0 (0 = off)");
  if (!(code_suspect_s >= 0)) return fail("code_suspect_s must be >= 0");
  if (nlos_map_batch_keyframes < 1) return fail("nlos_map_batch_keyframes must be >= 1");
  if (!(map_offset_rw_m_per_sqrt_s >= 0)) return fail("map_offset_rw_m_per_sqrt_s must be >= 0");
  if (!(map_offset_rw_m_per_sqrt_m >= 0)) return fail("map_offset_rw_m_per_sqrt_m must be >= 0");
  if (!(map_offset_prior_sigma_m > 0)) return fail("map_offset_prior_sigma_m must be > 0");
  if (!(drift_rw_up_m_per_sqrt_m >= 0)) return fail("drift_rw_up_m_per_sqrt_m must be >= 0");
  if (!(map_offset_rate_prior_sigma > 0)) return fail("map_offset_rate_prior_sigma must be > 0");
  if (!(map_offset_rate_rw_per_sqrt_m >= 0)) return fail("map_offset_rate_rw_per_sqrt_m must be >= 0");
  if (!(fix_max_cn0_deficit_db > 0)) return fail("fix_max_cn0_deficit_db must be > 0");
  if (!(hold_sigma_cycles >= 0)) return fail("hold_sigma_cycles must be >= 0");
  if (min_epoch_code_pairs < 0) return fail("min_epoch_code_pairs must be >= 0");
  if (hold_min_pairs < 0) return fail("hold_min_pairs must be >= 0");
  if (!(min_success_rate >= 0 && min_success_rate < 1)) return fail("min_success_rate in [0, 1)");
  if (!(max_adop_cycles > 0)) return fail("max_adop_cycles must be > 0");
  if (!(min_lock_s >= 0)) return fail("min_lock_s must be >= 0");
  if (cold_fix_confirm_epochs < 1) return fail("cold_fix_confirm_epochs must be >= 1");
  if (!(cold_fix_max_adop_cycles > 0)) return fail("cold_fix_max_adop_cycles must be > 0");
  if (cold_fix_min_ambiguities < 0) return fail("cold_fix_min_ambiguities must be >= 0");
  if (!(cold_fix_recent_s >= 0)) return fail("cold_fix_recent_s must be >= 0");
  return true;
}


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
    FrameRec& a = *prev->second;
    const double distance_m = (Eigen::Map<const Eigen::Vector3d>(current.pose) -
                               Eigen::Map<const Eigen::Vector3d>(kf.pose)).norm();
    m.cur->step_distance_m = distance_m;
    m.cur->step_sigma_m = m.OffsetStepSigma(current.t - kf.t, distance_m);
    if (m.o.map_offset_drift_rate) {  // the slope carries on: delta_b = delta_a + R rho_a d
      m.cur->step_yaw_rad = m.o.drift_rate_vehicle_frame ? HeadingYawRad(kf.pose) : 0.0;
      m.cur->rate = a.rate;
      const Eigen::Vector3d step = MapOffsetDriftStepEnu(a.rate.data(), distance_m, m.cur->step_yaw_rad);
      for (int k = 0; k < 3; ++k) m.cur->offset[k] += step[k];
    }
    m.cur->offset_res.push_back(m.OffsetStep(a, *m.cur));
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
  const bool on_map = m.o.vs.map != VsMap::kLio;
  NlosMap& vs_map = m.o.vs.map == VsMap::kFixed ? m.vs_map : m.map;
  if (on_map && vs_map.NumKeyframes() == 0) return;  // the first keyframes: no map yet
  // On the corrected NLOS map (world frame) the VS see the world pose, map pose + offset; on
  // the drifted one (the LIO's frame) and on the LIO's own map, the map pose.
  const bool world = on_map && m.o.corrected_map && m.o.map_offset;
  double info = 0.0;
  for (const auto& ep : m.cur->epochs) info += ep->real_information;
  const std::vector<int> pick = SelectVirtualSatellites(
      static_cast<int>(obs.size()), m.o.vs.points_per_keyframe,
      m.o.vs.seed ^ (static_cast<uint64_t>(current.id) * 0x9E3779B97F4A7C15ULL));
  std::vector<VirtualSatellite> found;
  found.reserve(pick.size());
  const Eigen::Map<const Eigen::Vector3d> p_map(current.pose);
  const Eigen::Quaterniond q(current.pose[6], current.pose[3], current.pose[4], current.pose[5]);
  const Eigen::Vector3d delta = world ? Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(m.cur->offset.data()))
                                      : Eigen::Vector3d::Zero();
  for (int i : pick) {
    VirtualSatellite v;
    v.p_lidar_m = obs[i].p_lidar_m;
    if (on_map) {
      const Eigen::Vector3d p_enu =
          q.normalized() * (m.vs_extrinsic.q_body_lidar * v.p_lidar_m + m.vs_extrinsic.t_body_lidar_m) +
          p_map + delta;
      if (!vs_map.NearestPlane(p_enu, m.o.vs.plane_neighbours, m.o.vs.plane_max_distance_m,
                              m.o.vs.plane_max_deviation_m, &v.p_a_enu_m, &v.n_enu)) {
        continue;
      }
    } else {
      v.p_a_enu_m = obs[i].p_a_enu_m;
      v.n_enu = obs[i].n_enu;
    }
    found.push_back(v);
  }
  stats_.vs_candidates += static_cast<int>(pick.size());
  const double w = VsBalanceWeight({info, static_cast<int>(found.size()), m.o.vs.sigma_m, m.o.vs.vs_weight});
  if (!(w > 0.0)) return;  // no real satellite in the frame: nothing to balance
  for (const VirtualSatellite& v : found) {
    Residual r;
    if (world) {
      r.cost.reset(CreateWorldVirtualSatelliteFactor(v, m.vs_extrinsic, m.o.vs.sigma_m, w));
      r.blocks = {current.pose, m.cur->offset.data()};
    } else {
      r.cost.reset(CreateVirtualSatelliteFactor(v, m.vs_extrinsic, m.o.vs.sigma_m, w));
      r.blocks = {current.pose};
    }
    r.loss = &m.huber;  // moving vehicles and wrong correspondences
    r.vs = true;
    m.cur->vs.push_back(std::move(r));
  }
  stats_.vs_factors += static_cast<int>(found.size());
  stats_.vs_s += Since(t0);
}

void TdlaWindow::AddToProblem(ceres::Problem* problem, const std::vector<lio::WindowFrame>&) {
  Impl& m = *impl_;
  m.vs_ids.clear();
  auto add = [&](Residual& r) {
    r.id = nullptr;
    if (r.dropped) return;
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
    if (m.o.map_offset && m.o.map_offset_drift_rate) problem->AddParameterBlock(f.rate.data(), 3);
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

void TdlaWindow::AfterSolve(ceres::Problem* problem, const std::vector<lio::WindowFrame>&,
                            bool final_round) {
  Impl& m = *impl_;
  if (!final_round || !m.cur) return;
  const auto t0 = Clock::now();
  m.Solved(problem, &stats_);
  // The triple difference of the next epoch refers to the solved position.
  if (!m.cur->epochs.empty() && m.o.UsesTripleDifference()) {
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
      if (m.o.map_offset_drift_rate) {  // no slope known at the start
        Residual rr;
        rr.cost.reset(CreateMapOffsetPriorFactor(Eigen::Vector3d::Zero(), m.o.map_offset_rate_prior_sigma));
        rr.blocks = {m.cur->rate.data()};
        m.cur->offset_res.push_back(std::move(rr));
      }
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
    // The map serves the NLOS exclusion and the virtual satellites on it (also in 3dla).
    const bool map_needed = m.o.nlos_exclusion || m.VsOnNlosMap();
    if (!points_lidar.empty() && map_needed) {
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
      m.map_pending.push_back({current.id, pose, std::move(body), std::move(top),
                               out.quality == RtkQuality::kFix});
      // The map is re-indexed when keyframes are added: in batches (a rebuild per keyframe
      // would dominate the run time); with the corrected map the held poses follow the graph.
      if (static_cast<int>(m.map_pending.size()) >= m.o.nlos_map_batch_keyframes) {
        for (auto& k : m.map_pending) {
          if (k.fixed && m.VsOnFixedMap()) m.vs_map.AddKeyframe(k.id, k.pose, k.points, k.top_ring);
          m.map.AddKeyframe(k.id, k.pose, k.points, k.top_ring);
        }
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
      if (m.VsOnFixedMap()) m.vs_map.UpdatePoses(held);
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
      if (m.o.map_offset_drift_rate) {
        d.insert(it->second->rate.data());
        drop->push_back(it->second->rate.data());
      }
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
