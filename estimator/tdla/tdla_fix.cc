// TdlaWindow::Impl::Solved: after the window's solve, the float ambiguities and their
// covariance, LAMBDA with the fix gates, the fixed solution and its validation.
#include "estimator/tdla/tdla_window_impl.h"

#include <optional>

namespace canyon::tdla {
namespace {

// The residual of a block in the solved problem, without its loss (nullopt: not in it).
std::optional<double> RawResidual(ceres::Problem* problem, const Residual& r) {
  double v = 0.0;
  if (r.id == nullptr || !problem->EvaluateResidualBlock(r.id, false, nullptr, &v, nullptr)) return std::nullopt;
  return v;
}

// Outlier pairs per master: when more than half of a master's pairs are outliers, the master
// is the outlier, not the satellites.
struct MasterVotes {
  std::map<int, int> bad, pairs;
  void Add(int master, bool is_bad) {
    ++pairs[master];
    if (is_bad) ++bad[master];
  }
  bool MasterBad(int master) const {
    auto b = bad.find(master);
    return b != bad.end() && 2 * b->second > pairs.at(master);
  }
};

// |DD carrier residual| (cycles) of a pair at integer n on the poses pk, pc and offset off: the
// fixed solution's test against max_fixed_phase_residual_cycles.
double FixedPhaseResidualCycles(const Amb& am, const double* pk, const double* pc, double n,
                                const double* off) {
  return std::abs(DdCarrierResidual(am.m, pk, pc, n, off) * am.m.sigma_m / am.m.wavelength_m);
}

}  // namespace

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
  // Post-fit DD code residuals: the worst pair beyond max_code_residual_sigma (an NLOS the map
  // missed, strong multipath) leaves the problem, and its satellite loses code (and with it
  // the carrier, see Prepare) for code_suspect_s (the master, when most of its pairs are
  // beyond: then all of those leave); its pairs of this epoch stay float. One satellite per
  // epoch: a window that is off as a whole shows large residuals everywhere, and should not
  // lose its GNSS to that.
  std::set<int> code_bad_obs;
  if (o.max_code_residual_sigma > 0) {
    MasterVotes votes;
    std::vector<bool> beyond(ep->code.size(), false);
    double worst_norm = 0.0;
    int worst = -1;
    for (size_t k = 0; k < ep->code.size(); ++k) {
      const std::optional<double> rr = RawResidual(problem, ep->res[ep->code[k].res_index]);
      if (!rr) continue;
      beyond[k] = std::abs(*rr) > o.max_code_residual_sigma;
      votes.Add(ep->code[k].master_obs, beyond[k]);
      if (beyond[k] && std::abs(*rr) > worst_norm) worst = static_cast<int>(k), worst_norm = std::abs(*rr);
    }
    if (worst >= 0) {
      const CodePair& c = ep->code[worst];
      const bool master_bad = votes.MasterBad(c.master_obs);
      const int obs = master_bad ? c.master_obs : c.sat_obs;
      code_bad_obs.insert(obs);
      for (size_t k = 0; k < ep->code.size(); ++k) {
        const bool leaves = master_bad ? ep->code[k].master_obs == obs && beyond[k] : static_cast<int>(k) == worst;
        if (leaves) ep->res[ep->code[k].res_index].dropped = true;
      }
      ++st->code_outliers;
      code_suspect_until[ep->sd.obs[obs].sat.Index()] = ep->t.PlusSeconds(o.code_suspect_s);
    }
  }
  // Post-fit DD carrier residuals: a pair above the threshold is an outlier (an undetected
  // NLOS or slip); its satellite (or the master, when most of its pairs are bad) loses its
  // carrier for carrier_suspect_s, and the pair is left out of the fix.
  {
    MasterVotes votes;
    for (auto& a : ep->ambs) {
      const std::optional<double> rr = RawResidual(problem, ep->res[a->res_index]);
      if (!rr) continue;
      a->outlier = std::abs(*rr * a->m.sigma_m) > o.max_phase_residual_m;
      votes.Add(a->master_obs, a->outlier);
    }
    for (auto& a : ep->ambs) {
      if (!a->outlier) continue;
      ++st->phase_outliers;
      const SatId bad = ep->sd.obs[votes.MasterBad(a->master_obs) ? a->master_obs : a->sat_obs].sat;
      suspect_until[bad.Index()] = ep->t.PlusSeconds(o.carrier_suspect_s);
    }
    for (auto& a : ep->ambs) {
      if (code_bad_obs.count(a->sat_obs) != 0 || code_bad_obs.count(a->master_obs) != 0) a->outlier = true;
    }
  }
  // Information of the window (all blocks, tangent space).
  std::vector<double*> blocks = ParameterBlocksInResidualOrder(problem);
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
  // The fixed solution's bookkeeping: the frame is fixed on these pairs' integers.
  auto commit = [&](const std::vector<Amb*>& pairs, const std::vector<int64_t>& integers) {
    ++st->fixes;
    cold_gate.NoteFix(ep->t);
    out.quality = RtkQuality::kFix;
    for (size_t k = 0; k < pairs.size(); ++k) cur->fixed.emplace_back(pairs[k], static_cast<double>(integers[k]));
    std::map<SatId, size_t> rec;
    for (size_t k = 0; k < out.sats.size(); ++k) rec[out.sats[k].sat] = k;
    for (size_t k = 0; k < pairs.size(); ++k) {
      const SdObservation& s = ep->sd.obs[pairs[k]->sat_obs];
      const SdObservation& w = ep->sd.obs[pairs[k]->master_obs];
      out.sats[rec[s.sat]].fixed_ambiguity[s.frequency] = integers[k];
      out.sats[rec[w.sat]].fixed_ambiguity[s.frequency] = 0;
    }
  };
  // Held chains (hold_min_pairs): when LAMBDA cannot run (fewer fixable pairs than it needs,
  // or an epoch of held carriers only) but every fixable pair continues a held chain, and there
  // are hold_min_pairs of them. Their blocks are tied to the held integers by the links, so the
  // solved window already is the fixed solution on them; it is taken when every block lies
  // within kHeldValueTolCycles of its integer and every carrier residual at that integer within
  // max_fixed_phase_residual_cycles (the fixed solution's test). Not when LAMBDA fails on a
  // set with new pairs: tried (session 14), it kept urban_canyon_2 seed 2's wrong cold fix at
  // t = 330 s longer (28 % of the fixed epochs wrong against 21 %) and changed nothing on
  // urban_canyon_1 seed 1 and urban_canyon_2 seeds 1 and 3.
  if (ep->held_only || static_cast<int>(fixable.size()) < o.min_fix_ambiguities) {
    int held = 0;
    for (const Amb* am : fixable) held += am->on_held_chain ? 1 : 0;
    if (o.hold_min_pairs <= 0 || held < o.hold_min_pairs || held != static_cast<int>(fixable.size())) return;
    constexpr double kHeldValueTolCycles = 0.1;
    std::vector<int64_t> n;
    for (const Amb* am : fixable) {
      const double rounded = std::round(am->value);
      if (std::abs(am->value - rounded) > kHeldValueTolCycles ||
          !(FixedPhaseResidualCycles(*am, ep->pose_k, ep->pose_k1, rounded, ep->offset) <=
            o.max_fixed_phase_residual_cycles)) {
        ++st->fixes_rejected;
        return;
      }
      n.push_back(static_cast<int64_t>(rounded));
    }
    ++st->held_fixes;
    commit(fixable, n);
    return;
  }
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
  // ADOP without the virtual satellites: H is a sum over residual blocks, so the VS rows'
  // share is taken out (one Jacobian of the VS rows instead of a second one of the window).
  if (!vs_ids.empty()) {
    std::vector<ceres::ResidualBlockId> all, vs_rows;  // in the problem's order (determinism)
    problem->GetResidualBlocks(&all);
    for (auto id : all) {
      if (vs_ids.count(id) != 0) vs_rows.push_back(id);
    }
    Result<WindowInformation> w_vs = ComputeInformation(problem, blocks, vs_rows);
    if (w_vs) {
      Result<Eigen::MatrixXd> Q = AmbiguityCovariance(H - w_vs->H, amb_cols);
      if (Q) {
        Result<double> ad = AdopOf(*Q);
        if (ad) out.adop_no_vs_cycles = *ad;
      }
    }
  } else {
    out.adop_no_vs_cycles = out.adop_cycles;
  }
  // The ratio test alone passes weak models (few ambiguities, ADOP near a cycle after an
  // outage): a fix also needs the ADOP below max_adop_cycles and the bootstrapped success rate
  // (Teunissen 1998) at least min_success_rate.
  auto passes = [&](const WindowFix& f) {
    return f.fixed && f.success_rate_bootstrap >= o.min_success_rate &&
           f.adop_cycles <= o.max_adop_cycles;
  };
  // Partial fixing: when the whole set fails, the pairs with the largest variance (new chains,
  // low satellites) leave until the rest passes the same tests (window_ambiguity.h); only a
  // warm subset (min_fix_ambiguities of it on held chains) is taken: a cold subset of a
  // biased float fixed wrong integers on urban_canyon_2 (docs/tdla.md).
  if (!passes(*fix) && o.partial_fix && fix->attempted) {
    std::vector<int> keep = PartialFixSubset(fix->Q, a, lambda_options, o.max_adop_cycles,
                                             o.min_success_rate, o.min_fix_ambiguities);
    int held = 0;
    for (int k : keep) held += fixable[k]->on_held_chain ? 1 : 0;
    if (held < o.min_fix_ambiguities) keep.clear();
    if (!keep.empty()) {
      std::vector<Amb*> sub;
      std::vector<int> sub_cols;
      Eigen::VectorXd sub_a(static_cast<int>(keep.size()));
      for (size_t k = 0; k < keep.size(); ++k) {
        sub.push_back(fixable[keep[k]]);
        sub_cols.push_back(amb_cols[keep[k]]);
        sub_a(static_cast<int>(k)) = a(keep[k]);
      }
      Result<WindowFix> pf = FixWindowAmbiguities(H, sub_cols, sub_a, lambda_options, o.min_fix_ambiguities);
      if (pf && passes(*pf)) {
        fix = std::move(pf);
        fixable = std::move(sub);
        ++st->partial_fixes;
      }
    }
  }
  if (fix->fixed && !passes(*fix)) {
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
    worst = std::max(worst, FixedPhaseResidualCycles(*fixable[k], pk.data(), pc.data(),
                                                     static_cast<double>(fix->integers(static_cast<int>(k))), offp));
  }
  if (!(worst <= o.max_fixed_phase_residual_cycles)) {
    ++st->fixes_rejected;
    return;
  }
  std::vector<FixCandidatePair> candidate;
  for (size_t k = 0; k < fixable.size(); ++k) {
    const Amb& am = *fixable[k];
    candidate.push_back({am.key, fix->integers(static_cast<int>(k)),
                         am.on_held_chain});
  }
  if (!cold_gate.Accept(candidate, fix->adop_cycles, ep->t, static_cast<int>(ep->ambs.size()))) {
    ++st->cold_fixes_waiting;
    return;
  }
  std::vector<int64_t> n;
  for (size_t k = 0; k < fixable.size(); ++k) n.push_back(fix->integers(static_cast<int>(k)));
  commit(fixable, n);
  out.p_antenna_enu_m = FrameAntennaWorld(pc.data(), off.data());
}

}  // namespace canyon::tdla
