// TdlaWindow::Impl::Prepare: one GNSS epoch made ready for the window (satellite states, SD
// observations, NLOS exclusion, cycle slips, the DD code / carrier / Doppler factors).
#include "estimator/tdla/code_reanchor.h"
#include "estimator/tdla/map_offset_factor.h"
#include "estimator/tdla/tdla_window_impl.h"

namespace canyon::tdla {

void TdlaWindow::Impl::ReanchorOnCode(const std::vector<DdCodeMeasurement>& ms,
                                      const lio::WindowFrame& kf, const lio::WindowFrame& c,
                                      double* offset, const GnssEpochInput& in, TdlaStats* st) {
  CodeReanchorOptions ro;
  ro.gate_m = o.max_code_innovation_m;
  ro.min_pairs = std::max(ro.min_pairs, o.min_epoch_code_pairs);
  const std::optional<Eigen::Vector3d> d = CodeOffsetCorrection(ms, kf.pose, c.pose, offset, ro);
  if (!d) {
    reanchor_votes = 0;
    return;
  }
  // The same offset (within 3 m) from kReanchorConfirmEpochs epochs in a row, 0.3 s apart at
  // most: one epoch's codes in a canyon can agree on a wrong place.
  const Eigen::Vector3d target = Eigen::Map<const Eigen::Vector3d>(offset) + *d;
  const bool same = reanchor_votes > 0 && (target - reanchor_target).norm() < 3.0 &&
                    std::abs(in.rover->time - reanchor_time) < 0.3;
  reanchor_votes = same ? reanchor_votes + 1 : 1;
  reanchor_target = target;
  reanchor_time = in.rover->time;
  if (reanchor_votes < kReanchorConfirmEpochs) return;
  reanchor_votes = 0;
  for (int a = 0; a < 3; ++a) offset[a] += (*d)[a];
  // The step from the previous keyframe's offset (random walk or drift rate) would pull the
  // jump back: loosened to it. The step is the residual whose middle block is this offset
  // ({delta_a, delta_b} or {delta_a, rho_a, delta_b, rho_b}, Impl::OffsetStep).
  cur->step_sigma_m = Eigen::Vector3d::Constant(std::max(d->norm(), 1.0));
  for (Residual& r : cur->offset_res) {
    if (r.blocks.size() >= 2 && r.blocks[r.blocks.size() / 2] == offset) r.cost.reset(OffsetStepCost(*cur));
  }
  // The carrier chains carry ambiguities that absorbed the lost track: they restart here (the
  // epoch's carrier pairs below open new ones at the shifted antenna).
  last_amb.clear();
  ++st->code_reanchors;
}

bool TdlaWindow::Impl::HoldNlosFlag(SatId sat, bool blocked, GpsTime t) {
  if (!(o.nlos.flag_hold_s > 0)) return blocked;
  if (blocked) {
    nlos_last_blocked[sat.Index()] = t;
    return true;
  }
  auto last = nlos_last_blocked.find(sat.Index());
  return last != nlos_last_blocked.end() && t - last->second <= o.nlos.flag_hold_s + 1e-6;
}

void TdlaWindow::Impl::KeepHeldCarriersOnly(Epoch* ep) const {
  // The carrier pairs linked to the previous kept epoch's block of a held chain (a link
  // residual right after the carrier's, see Prepare).
  std::vector<size_t> keep;
  for (size_t k = 0; k < ep->ambs.size(); ++k) {
    const Amb& a = *ep->ambs[k];
    if (a.linked_to != nullptr && a.on_held_chain) keep.push_back(k);
  }
  ep->has_drift = false;
  ep->real_information = 0.0;
  ep->code.clear();
  for (RtkSatRecord& r : ep->sats) r.used = false;
  if (o.hold_min_pairs <= 0 || static_cast<int>(keep.size()) < o.hold_min_pairs) {
    ep->res.clear();
    ep->ambs.clear();
    return;
  }
  std::vector<Residual> res;
  std::vector<std::unique_ptr<Amb>> ambs;
  for (size_t k : keep) {
    std::unique_ptr<Amb>& a = ep->ambs[k];
    const int carrier = a->res_index;
    a->res_index = static_cast<int>(res.size());
    res.push_back(std::move(ep->res[carrier]));
    res.push_back(std::move(ep->res[carrier + 1]));  // its constant-ambiguity link
    for (int i : {a->sat_obs, a->master_obs}) {
      for (RtkSatRecord& r : ep->sats) r.used = r.used || r.sat == ep->sd.obs[i].sat;
    }
    ambs.push_back(std::move(a));
  }
  ep->res = std::move(res);
  ep->ambs = std::move(ambs);
  ep->held_only = true;
}

TdlaWindow::Impl::MasterChange TdlaWindow::Impl::FindMasterChange(const AmbKey& key,
                                                                  GpsTime t) const {
  const auto [sat, master, freq] = key;
  MasterChange best;
  GpsTime best_t;
  auto fresh = [&](const Last& l) { return t - l.t <= o.max_link_gap_s; };
  // The chains (master, m) of the new master against an old master m, in key order.
  for (auto it = last_amb.lower_bound({master, -1, -1});
       it != last_amb.end() && std::get<0>(it->first) == master; ++it) {
    const int old_master = std::get<1>(it->first);
    if (std::get<2>(it->first) != freq || old_master == master || !fresh(it->second)) continue;
    const Last* via_s = nullptr;
    if (old_master != sat) {  // else s is the old master: N(s, m) = 0
      auto s = last_amb.find({sat, old_master, freq});
      if (s == last_amb.end() || !fresh(s->second)) continue;
      via_s = &s->second;
    }
    const GpsTime older = via_s && via_s->t < it->second.t ? via_s->t : it->second.t;
    if (best.via_w != nullptr && !(older > best_t)) continue;  // the most recent pair of chains
    best_t = older;
    best.via_w = it->second.amb;
    best.via_s = via_s ? via_s->amb : nullptr;
    best.held = best.via_w->HeldOrOnHeldChain() && (!via_s || best.via_s->HeldOrOnHeldChain());
    best.chain_start = best.via_w->chain_start;
    if (via_s && best.via_s->chain_start > best.chain_start) best.chain_start = best.via_s->chain_start;
  }
  return best;
}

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
      nlos[i] = el > 0 && cn0_provisional.Below(el, Cn0Of(*in.rover, e.obs[i]), o.nlos.cn0_only_margin_db);
      if (el > 0) nlos[i] = HoldNlosFlag(e.obs[i].sat, nlos[i], in.rover->time);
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
        // The ray starts at the receiver's world position (map pose + offset), also on the
        // drifted map (the LIO's frame): that misalignment, the LIO's drift, is what the
        // paper's "uncorrected map" ablation measures (until session 8 the drifted rays started
        // at the map pose, aligned with the map, and the ablation measured nothing).
        const LosClass c = map.Classify(p_enu, NlosMap::LosFromAzEl(e.azimuth_rad[i], el));
        const double cn0 = Cn0Of(*in.rover, e.obs[i]);
        bool b = c == LosClass::kBlocked;
        if (c == LosClass::kClear) cn0_template.Add(el, cn0);
        const std::optional<double> los_cn0 = cn0_template.At(el);
        const bool cn0_known = los_cn0 && std::isfinite(cn0);
        if (c == LosClass::kBlockedAboveMap) {
          // Above the LiDAR's view the wall is a guess: NLOS when the C/N0 is low too.
          b = !o.nlos.open_top_needs_low_cn0 || !cn0_known || cn0 < *los_cn0 - o.nlos.cn0_margin_db;
        } else if (c == LosClass::kClear && o.nlos.cn0_only_margin_db > 0) {
          // No map evidence (the blocking wall is outside the map): a C/N0 far below the
          // line-of-sight level still marks a reflected signal.
          b = cn0_template.Below(el, cn0, o.nlos.cn0_only_margin_db);
        }
        b = HoldNlosFlag(e.obs[i].sat, b, in.rover->time);
        it = blocked.emplace(e.obs[i].sat, b).first;
        if (b) {
          ep->sats[rec[e.obs[i].sat]].nlos_flag = true;
          ++ep->nlos;
        }
      }
      nlos[i] = it->second;
    }
  }
  // Codes far below the line-of-sight C/N0 template, also of satellites the map lets through:
  // their carriers stay, their codes lose weight (code_deweight_margin_db).
  std::vector<bool> weak_code(n, false);
  if (o.nlos_exclusion && map.NumKeyframes() > 0 && o.nlos.code_deweight_margin_db > 0) {
    for (int i = 0; i < n; ++i) {
      const double el = e.obs[i].elevation_rad;
      weak_code[i] = el > 0 && cn0_template.Below(el, Cn0Of(*in.rover, e.obs[i]),
                                                  o.nlos.code_deweight_margin_db);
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
  if (o.UsesTripleDifference()) {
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
      st->lli_slips += slip[i] ? 1 : 0;  // run.json counts the LLI slips here too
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
    auto code_sus = code_suspect_until.find(s.sat.Index());
    usable_code[i] = e.above_mask[i] && s.has_code() && !nlos[i] && !e.Excluded(i) &&
                     (code_sus == code_suspect_until.end() || ep->t > code_sus->second);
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
  // DD code (the carrier's masters first: sticky_master).
  std::vector<bool> sticky_master(n, false);
  for (int i = 0; i < n; ++i) {
    sticky_master[i] = carrier_masters.count({e.obs[i].sat.Index(), e.obs[i].frequency}) != 0;
  }
  const std::vector<DdPair> code_pairs =
      FormDdPairs(e.obs, usable_code, rtk.qzss_with_gps, sticky_master, o.master_hysteresis_deg * kDegToRad);
  std::vector<DdCodeMeasurement> codes;
  for (const DdPair& p : code_pairs) {
    const SdObservation& s = e.obs[p.sat];
    const SdObservation& w = e.obs[p.master];
    DdCodeMeasurement m;
    m.link = ep->link;
    m.s = dsat[p.sat];
    m.w = dsat[p.master];
    m.dd_code_m = s.sd_code_m() - w.sd_code_m();
    m.sigma_m = DdFactorSigmas(o.weights, var_sd[p.sat], var_sd[p.master], 1.0).code_m;
    if (weak_code[p.sat] || weak_code[p.master]) {
      m.sigma_m *= o.nlos.code_deweight_factor;
      ++st->codes_deweighted;
    }
    codes.push_back(m);
  }
  if (ep->offset != nullptr && o.code_reanchor) ReanchorOnCode(codes, kf, c, ep->offset, in, st);
  for (size_t k = 0; k < codes.size(); ++k) {
    const DdPair& p = code_pairs[k];
    const DdCodeMeasurement& m = codes[k];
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
    r.loss = code_loss.get();
    ep->code.push_back({static_cast<int>(ep->res.size()), p.sat, p.master});
    ep->res.push_back(std::move(r));
    ep->real_information += 1.0 / (m.sigma_m * m.sigma_m);
    ++ep->code_pairs;
    mark_used(p.sat);
    mark_used(p.master);
  }
  // DD carrier with one ambiguity block per pair, linked to the previous kept epoch.
  const std::vector<DdPair> carrier_pairs =
      FormDdPairs(e.obs, usable_phase, rtk.qzss_with_gps, sticky_master, o.master_hysteresis_deg * kDegToRad);
  carrier_masters.clear();
  std::map<int, int> pairs_of_master, jumps_of_master;  // observation index -> count
  std::vector<DdPair> jumped;
  for (const DdPair& p : carrier_pairs) {
    carrier_masters.insert({e.obs[p.master].sat.Index(), e.obs[p.master].frequency});
    ++pairs_of_master[p.master];
  }
  for (const DdPair& p : carrier_pairs) {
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
    const bool no_slip = !slip[p.sat] && !slip[p.master];
    bool link = last != last_amb.end() && ep->t - last->second.t <= o.max_link_gap_s && no_slip;
    // A new master: the pair continues the chains of (s, m) and (w, m) of the old master m.
    MasterChange change = link || !no_slip || !o.bridge_master_changes
                              ? MasterChange{}
                              : FindMasterChange(a->key, ep->t);
    // A new chain starts at the ambiguity the predicted state implies; a link or a bridge
    // carries one on.
    const double predicted = DdCarrierAmbiguityAt(m, kf.pose, c.pose, ep->offset);
    a->value = predicted;
    if (link) {
      a->value = last->second.amb->value;
    } else if (change.via_w != nullptr) {
      a->value = (change.via_s ? change.via_s->value : 0.0) - change.via_w->value;
    }
    // The chain carried on against the predicted state: a jump beyond what the LIO's
    // prediction can be off over the gap is a slip or a reflection's onset that neither the
    // LLI nor the triple difference saw (too few signals to judge; docs/tdla.md "Cycle slips").
    if ((link || change.via_w != nullptr) && o.lidar_slip_detection && o.link_jump_gate_m > 0 &&
        CarriedAmbiguityJumps(predicted - a->value, m.wavelength_m,
                              link ? ep->t - last->second.t : o.max_link_gap_s, o.link_jump_gate_m,
                              o.link_jump_gate_mps)) {
      link = false;
      change = MasterChange{};
      a->value = predicted;
      ++st->link_jumps;
      if (o.link_jump_suspends) {
        // A jump by metres is as likely a reflection's onset as a slip: the carrier leaves
        // like a post-fit outlier's (below), not only its chain.
        jumped.push_back(p);
        ++jumps_of_master[p.master];
        continue;
      }
    }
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
      a->on_held_chain = a->linked_to->HeldOrOnHeldChain();
      Residual l;
      l.loss = &phase_huber;
      l.cost.reset(CreateAmbiguityFactor(sig.ambiguity_cycles));
      l.blocks = {&a->value, &last->second.amb->value};
      ep->res.push_back(std::move(l));
    } else if (change.via_w != nullptr) {
      a->chain_start = change.chain_start;
      a->on_held_chain = change.held;
      Residual l;
      l.loss = &phase_huber;
      // Two links' worth of change (the difference of two chains).
      l.cost.reset(CreateMasterChangeFactor(std::sqrt(2.0) * sig.ambiguity_cycles, change.via_s != nullptr));
      l.blocks = change.via_s ? std::vector<double*>{&a->value, &change.via_s->value, &change.via_w->value}
                              : std::vector<double*>{&a->value, &change.via_w->value};
      ep->res.push_back(std::move(l));
      ++st->master_changes;
    }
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
  // The jumped carriers' satellite loses its carrier for carrier_suspect_s: the master when
  // half or more of its pairs (two at least) jumped, each pair's other satellite otherwise.
  for (const DdPair& p : jumped) {
    const int j = jumps_of_master[p.master];
    const bool master_bad = j >= 2 && 2 * j >= pairs_of_master[p.master];
    const SatId bad = e.obs[master_bad ? p.master : p.sat].sat;
    suspect_until[bad.Index()] = ep->t.PlusSeconds(o.carrier_suspect_s);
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
    // them, one reflected code would move the solution. The epoch is left to the LIO (also its
    // carriers: with so few signals neither the slip test nor the outlier test can judge
    // them, and keeping the continuing chains' carriers through such epochs drove
    // urban_canyon_2 seed 3 tens of metres off, session 10). Except the carriers of held
    // chains (hold_min_pairs): their integers are known, and a reflection or slip on one
    // shows as a carrier residual against them.
    KeepHeldCarriersOnly(ep.get());
    if (ep->held_only) ++st->held_only_epochs;
  }
  if (ep->code_pairs < 3) ++st->epochs_few_sats;
  ++st->epochs_attached;
  return ep;
}

}  // namespace canyon::tdla
