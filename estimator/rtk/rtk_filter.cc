#include "estimator/rtk/rtk_filter.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/geodesy.h"
#include "estimator/dd/dd_carrier.h"
#include "estimator/dd/dd_covariance.h"
#include "estimator/dd/dd_pseudorange.h"
#include "estimator/dd/master_selection.h"
#include "estimator/rtk/ambiguity_fix.h"
#include "estimator/rtk/dd_code_position.h"
#include "estimator/rtk/kalman_update.h"
#include "estimator/rtk/range_model.h"
#include "estimator/rtk/sd_code_fde.h"
#include "estimator/rtk/sd_epoch.h"

namespace canyon {
namespace {

// DD rows of one observable with the innovation gate: pairs kept and their residuals.
struct DdRows {
  std::vector<DdPair> pairs;
  std::vector<double> residual_m;
};

DdRows FormRows(const SdEpoch& e, const std::vector<bool>& usable, DdObservable kind,
                const RtkState& state, const RtkOptions& options) {
  DdRows rows;
  for (const DdPair& p : FormDdPairs(e.obs, usable, options.qzss_with_gps)) {
    const SdObservation& s = e.obs[p.sat];
    const SdObservation& w = e.obs[p.master];
    double v;
    if (kind == DdObservable::kCode) {
      v = DdPseudorangeResidual(s, w);
    } else {
      v = DdCarrierResidual(s, w, state.x()(state.AmbIndex(s.sat, s.frequency)),
                            state.x()(state.AmbIndex(w.sat, w.frequency)));
    }
    if (!std::isfinite(v) || std::abs(v) > options.max_innovation_m) continue;
    rows.pairs.push_back(p);
    rows.residual_m.push_back(v);
  }
  return rows;
}

// Rover clock offset (s): median of code minus modelled range over the first-band codes. Only
// for the solution's time tag; ionosphere and noise leave it good to some 10 ns.
double ReceiverClockS(const ObsEpoch& rover, const std::map<SatId, SatState>& states,
                      const Eigen::Vector3d& p) {
  std::vector<double> c;
  for (const SatObservation& so : rover.sats) {
    auto it = states.find(so.sat);
    if (it == states.end()) continue;
    for (const SignalObservation& s : so.signals) {
      if (!s.has_code() || s.pseudorange_m <= 0) continue;
      const RangeModel m = ModelRange(it->second, p, rover.time);
      if (m.elevation_rad > 0) c.push_back((s.pseudorange_m - m.range_m) / kSpeedOfLight);
      break;
    }
  }
  if (c.empty()) return 0.0;
  std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
  return c[c.size() / 2];
}

}  // namespace

RtkFilter::RtkFilter(const RtkOptions& options, const SignalPlan& plan,
                     const Eigen::Vector3d& p_base_ecef_m)
    : options_(options), plan_(plan), p_base_(p_base_ecef_m), state_(options.dynamics),
      slips_(options) {
  for (int s = 0; s < kNumSystems; ++s) preferred_band_[s] = plan_.Band(GnssSystem(s), 0);
}

void RtkFilter::UpdateAmbiguities(const SdEpoch& e, double dt, int* slips,
                                  std::vector<bool>* half_cycle) {
  for (int i : state_.ActiveAmbiguities()) {
    AmbiguityInfo& info = state_.info(i);
    ++info.outage;
    if (options_.ar_mode == ArMode::kInstantaneous || info.outage > options_.max_outage_epochs) {
      state_.Deactivate(i);
    }
  }
  const SlipResult sr = slips_.Detect(e.time, e.obs);
  *slips = sr.lli_slips + sr.gf_slips + sr.doppler_slips;
  *half_cycle = sr.half_cycle;
  for (size_t i = 0; i < e.obs.size(); ++i) {
    const int a = state_.AmbIndex(e.obs[i].sat, e.obs[i].frequency);
    if ((sr.slip[i] || e.Excluded(i)) && state_.active(a)) state_.Deactivate(a);
  }
  const double q = options_.ambiguity_process_noise_cycles;
  for (int i : state_.ActiveAmbiguities()) state_.P()(i, i) += q * q * std::abs(dt);
  const double var0 = options_.initial_ambiguity_sigma_cycles * options_.initial_ambiguity_sigma_cycles;
  for (size_t i = 0; i < e.obs.size(); ++i) {
    const SdObservation& o = e.obs[i];
    const int a = state_.AmbIndex(o.sat, o.frequency);
    if (state_.active(a) || !o.has_phase() || !o.has_code() || e.Excluded(i)) continue;
    state_.Init(a, o.sd_phase_cycles() - o.sd_code_m() / o.wavelength_m, var0);
    state_.info(a) = AmbiguityInfo{};
  }
}

RtkEpochSolution RtkFilter::Process(const ObsEpoch& rover, const ObsEpoch* base,
                                    const EphemerisStore& eph) {
  RtkEpochSolution sol;
  sol.time = rover.time;
  sol.epoch_time = rover.time;
  const std::map<SatId, SatState> rover_states = ComputeSatStates(rover, eph, preferred_band_);
  // One record per rover satellite.
  std::map<SatId, size_t> rec;
  for (const SatObservation& so : rover.sats) {
    rec[so.sat] = sol.sats.size();
    RtkSatRecord r;
    r.sat = so.sat;
    sol.sats.push_back(r);
  }
  auto fill_geometry = [&](const Eigen::Vector3d& p) {
    for (RtkSatRecord& r : sol.sats) {
      auto it = rover_states.find(r.sat);
      if (it == rover_states.end()) continue;
      const RangeModel m = ModelRange(it->second, p, rover.time);
      r.azimuth_deg = m.azimuth_rad * kRadToDeg;
      r.elevation_deg = m.elevation_rad * kRadToDeg;
    }
  };
  if (base == nullptr) {
    if (last_position_) fill_geometry(*last_position_);
    return sol;
  }
  sol.age_s = rover.time - base->time;
  if (!base_states_time_ || *base_states_time_ != base->time) {
    base_states_ = ComputeSatStates(*base, eph, preferred_band_);
    base_states_time_ = base->time;
  }
  SdEpoch e = BuildSdEpoch(rover, *base, rover_states, base_states_, p_base_, plan_, options_);
  const double dt = last_time_ ? rover.time - *last_time_ : 0.0;
  const int nk = state_.num_kinematic();

  // 1. Code FDE: satellites whose SD code fails the w-test lose their rows for this epoch.
  if (options_.code_fde.enabled) {
    const SdCodeFdeResult fde = SdCodeFde(last_position_.value_or(p_base_), options_, &e);
    e.excluded = fde.excluded;
    sol.code_excluded = fde.num_excluded_sats;
  }

  // 2. Position prior.
  const std::optional<DdCodeSolution> code =
      SolveDdCodePosition(last_position_.value_or(p_base_), options_, &e);
  const double var_p = options_.position_sigma_m * options_.position_sigma_m;
  const bool reset = !options_.dynamics || !last_time_ || dt <= 0 || dt > options_.max_age_s ||
                     !state_.active(0);
  if (reset) {
    std::optional<Eigen::Vector3d> p0;
    if (code) p0 = code->p_ecef_m;
    else if (last_position_) p0 = last_position_;
    if (!p0) {
      last_time_ = rover.time;
      return sol;
    }
    for (int i = 0; i < 3; ++i) state_.Init(i, (*p0)(i), var_p);
    if (options_.dynamics) {
      const double var_v = options_.velocity_sigma_mps * options_.velocity_sigma_mps;
      for (int i = 3; i < 6; ++i) state_.Init(i, 0.0, var_v);
    }
  } else {
    // Constant velocity; white acceleration noise (ENU sigmas) over dt.
    Eigen::MatrixXd& P = state_.P();
    Eigen::VectorXd& x = state_.x();
    Eigen::MatrixXd F = Eigen::MatrixXd::Identity(6, 6);
    F.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * dt;
    x.head(6) = F * x.head(6);
    const Geodetic g = EcefToGeodetic(x.head<3>());
    const Eigen::Matrix3d R = RotationEnuToEcef(g.lat_rad, g.lon_rad);
    const Eigen::Vector3d q(options_.accel_sigma_h_mps2 * options_.accel_sigma_h_mps2,
                            options_.accel_sigma_h_mps2 * options_.accel_sigma_h_mps2,
                            options_.accel_sigma_v_mps2 * options_.accel_sigma_v_mps2);
    const Eigen::Matrix3d Qa = R * q.asDiagonal() * R.transpose();
    Eigen::MatrixXd Q(6, 6);
    Q << Qa * dt * dt * dt / 3, Qa * dt * dt / 2, Qa * dt * dt / 2, Qa * dt;
    const int n = state_.size();
    P.topLeftCorner(6, 6) = F * P.topLeftCorner(6, 6) * F.transpose() + Q;
    P.topRightCorner(6, n - 6) = F * P.topRightCorner(6, n - 6);
    P.bottomLeftCorner(n - 6, 6) = P.topRightCorner(6, n - 6).transpose();
  }
  UpdateRover(state_.x().head<3>(), options_, &e);

  // 3. Ambiguities.
  std::vector<bool> half_cycle;
  UpdateAmbiguities(e, dt, &sol.slips, &half_cycle);

  // 4. Measurement update with DD code and carrier.
  const int n_obs = static_cast<int>(e.obs.size());
  std::vector<bool> usable_code(n_obs), usable_phase(n_obs);
  auto set_usable = [&]() {
    for (int i = 0; i < n_obs; ++i) {
      const SdObservation& o = e.obs[i];
      usable_code[i] = e.above_mask[i] && o.has_code() && !e.Excluded(i);
      usable_phase[i] = e.above_mask[i] && o.has_phase() && !e.Excluded(i) &&
                        state_.active(state_.AmbIndex(o.sat, o.frequency));
    }
  };
  set_usable();
  {
    const DdRows phase = FormRows(e, usable_phase, DdObservable::kCarrier, state_, options_);
    const DdRows codes = FormRows(e, usable_code, DdObservable::kCode, state_, options_);
    const int mp = static_cast<int>(phase.pairs.size());
    const int mc = static_cast<int>(codes.pairs.size());
    if (mp + mc > 0) {
      const std::vector<int> idx = state_.ActiveStates();
      std::vector<int> col(state_.size(), -1);
      for (size_t i = 0; i < idx.size(); ++i) col[idx[i]] = static_cast<int>(i);
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(mp + mc, static_cast<int>(idx.size()));
      Eigen::VectorXd v(mp + mc);
      std::vector<double> var_phase(n_obs), var_code(n_obs);
      for (int i = 0; i < n_obs; ++i) {
        var_phase[i] = e.obs[i].var_phase_m2;
        var_code[i] = e.obs[i].var_code_m2;
      }
      for (int k = 0; k < mp; ++k) {
        const SdObservation& s = e.obs[phase.pairs[k].sat];
        const SdObservation& w = e.obs[phase.pairs[k].master];
        H.block<1, 3>(k, 0) = DdGeometryJacobian(s, w);
        H(k, col[state_.AmbIndex(s.sat, s.frequency)]) = s.wavelength_m;
        H(k, col[state_.AmbIndex(w.sat, w.frequency)]) = -w.wavelength_m;
        v(k) = phase.residual_m[k];
      }
      for (int k = 0; k < mc; ++k) {
        const SdObservation& s = e.obs[codes.pairs[k].sat];
        const SdObservation& w = e.obs[codes.pairs[k].master];
        H.block<1, 3>(mp + k, 0) = DdGeometryJacobian(s, w);
        v(mp + k) = codes.residual_m[k];
      }
      Eigen::MatrixXd R = Eigen::MatrixXd::Zero(mp + mc, mp + mc);
      if (mp > 0) R.topLeftCorner(mp, mp) = DdCovariance(phase.pairs, var_phase);
      if (mc > 0) R.bottomRightCorner(mc, mc) = DdCovariance(codes.pairs, var_code);
      (void)KalmanUpdate(idx, H, v, R, &state_.x(), &state_.P());
    }
  }

  // 5. Post-fit residuals: valid satellites.
  UpdateRover(state_.x().head<3>(), options_, &e);
  set_usable();
  const DdRows phase = FormRows(e, usable_phase, DdObservable::kCarrier, state_, options_);
  const DdRows codes = FormRows(e, usable_code, DdObservable::kCode, state_, options_);
  std::vector<bool> valid_phase(n_obs, false), valid_code(n_obs, false);
  for (const DdPair& p : phase.pairs) valid_phase[p.sat] = valid_phase[p.master] = true;
  for (const DdPair& p : codes.pairs) valid_code[p.sat] = valid_code[p.master] = true;
  std::map<SatId, bool> l1_sats;
  for (int i = 0; i < n_obs; ++i) {
    const SdObservation& o = e.obs[i];
    if (valid_phase[i]) {
      AmbiguityInfo& info = state_.info(state_.AmbIndex(o.sat, o.frequency));
      ++info.lock;
      info.outage = 0;
      if (o.frequency == 0) l1_sats[o.sat] = true;
    }
    RtkSatRecord& r = sol.sats[rec[o.sat]];
    r.used = r.used || valid_phase[i] || valid_code[i];
    if (o.frequency < 2) r.signal[o.frequency] = e.carrier_code[i];
  }
  for (const DdPair& p : phase.pairs) {
    const SdObservation& s = e.obs[p.sat];
    sol.sats[rec[s.sat]].master[s.frequency] = e.obs[p.master].sat;
    sol.sats[rec[e.obs[p.master].sat]].master[s.frequency] = e.obs[p.master].sat;
  }
  sol.num_sats = static_cast<int>(l1_sats.size());

  if (sol.num_sats >= 4) {
    sol.quality = RtkQuality::kFloat;
    sol.p_ecef_m = state_.x().head<3>();
    sol.cov_ecef_m2 = state_.P().topLeftCorner<3, 3>();
  } else if (code) {
    sol.quality = RtkQuality::kDgps;
    sol.p_ecef_m = code->p_ecef_m;
    sol.cov_ecef_m2 = Eigen::Matrix3d::Identity() * var_p;
  }

  // 6. Integer ambiguities.
  bool fixed = false;
  if (sol.quality == RtkQuality::kFloat && options_.ar_mode != ArMode::kOff) {
    std::vector<bool> fixable(n_obs, false);
    for (int i = 0; i < n_obs; ++i) {
      const SdObservation& o = e.obs[i];
      const AmbiguityInfo& info = state_.info(state_.AmbIndex(o.sat, o.frequency));
      fixable[i] = valid_phase[i] && info.lock > options_.min_lock_count && !half_cycle[i] &&
                   o.elevation_rad >= options_.ar_elevation_mask_deg * kDegToRad &&
                   options_.ArEnabledFor(o.sat.system);
    }
    const FixOutcome fix = ResolveAmbiguities(state_, e, fixable, options_);
    sol.ratio = fix.ratio;
    sol.adop_cycles = fix.adop_cycles;
    sol.success_rate_bootstrap = fix.success_rate_bootstrap;
    if (fix.fixed) {
      fixed = true;
      sol.quality = RtkQuality::kFix;
      sol.p_ecef_m = fix.x_kinematic.head<3>();
      sol.cov_ecef_m2 = fix.P_kinematic.topLeftCorner<3, 3>();
      sol.num_fixed_ambiguities = static_cast<int>(fix.pairs.size());
      for (size_t k = 0; k < fix.pairs.size(); ++k) {
        const SdObservation& s = e.obs[fix.pairs[k].sat];
        const SatId w = e.obs[fix.pairs[k].master].sat;
        RtkSatRecord& r = sol.sats[rec[s.sat]];
        r.fixed_ambiguity[s.frequency] = fix.integers(static_cast<int>(k));
        r.master[s.frequency] = w;
        RtkSatRecord& rw = sol.sats[rec[w]];
        rw.master[s.frequency] = w;
        rw.fixed_ambiguity[s.frequency] = 0;
      }
      ++consecutive_fixes_;
      if (options_.ar_mode == ArMode::kFixAndHold && consecutive_fixes_ >= options_.min_fix_to_hold) {
        HoldAmbiguities(fix, e, options_, &state_);
      }
    }
  }
  if (!fixed) consecutive_fixes_ = 0;
  (void)nk;

  last_time_ = rover.time;
  if (sol.quality != RtkQuality::kNone) {
    last_position_ = sol.p_ecef_m;
    sol.receiver_clock_s = ReceiverClockS(rover, rover_states, sol.p_ecef_m);
    sol.time = rover.time.PlusSeconds(-sol.receiver_clock_s);
  }
  fill_geometry(sol.quality != RtkQuality::kNone ? sol.p_ecef_m : state_.x().head<3>());
  return sol;
}

}  // namespace canyon
