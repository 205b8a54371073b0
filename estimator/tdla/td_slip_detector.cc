#include "estimator/tdla/td_slip_detector.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace canyon::tdla {

bool CarriedAmbiguityJumps(double predicted_minus_carried_cycles, double wavelength_m,
                           double gap_s, double gate_m, double gate_mps) {
  return std::abs(predicted_minus_carried_cycles) * wavelength_m > gate_m + gate_mps * gap_s;
}

TdSlipResult TdSlipDetector::Detect(GpsTime t, const std::vector<TdSignal>& signals) {
  const size_t n = signals.size();
  TdSlipResult res;
  res.slip.assign(n, false);
  res.td_slip.assign(n, false);
  res.undetermined.assign(n, true);
  res.td_cycles.assign(n, 0.0);
  std::vector<double> dm(n, 0.0);
  std::vector<double> pool;
  std::vector<GpsTime> prev_t(n);
  GpsTime latest_prev;
  bool any_prev = false;
  for (size_t i = 0; i < n; ++i) {
    const TdSignal& s = signals[i];
    if (!(s.wavelength_m > 0) || !std::isfinite(s.sd_phase_cycles)) continue;
    auto it = previous_.find(s.key);
    if (it == previous_.end()) continue;
    const double gap = t - it->second.t;
    if (!(gap > 0) || gap > options_.max_gap_s) continue;
    dm[i] = (s.wavelength_m * s.sd_phase_cycles - s.sd_range_m) - it->second.m_m;
    res.undetermined[i] = false;
    prev_t[i] = it->second.t;
    if (!any_prev || prev_t[i] > latest_prev) latest_prev = prev_t[i];
    any_prev = true;
    if (!s.lli_slip) pool.push_back(dm[i]);
  }
  // Reference signals: comparable, no LLI, not NLOS, and differenced over the same interval
  // (one dx; a signal back after a gap carries the drift of a longer interval).
  std::vector<int> refs;
  for (size_t i = 0; i < n; ++i) {
    if (!res.undetermined[i] && !signals[i].lli_slip && signals[i].reference &&
        std::abs(prev_t[i] - latest_prev) < 1e-3) {
      refs.push_back(static_cast<int>(i));
    }
  }
  double common = 0.0;
  bool have_common = false;
  if (options_.fit_min_signals > 0 && static_cast<int>(refs.size()) >= options_.fit_min_signals) {
    // dm_i = c - e_i . dx: least squares with the prior dx ~ N(0, displacement_prior_m^2). Each
    // signal is judged by its deleted residual (the fit without it: a slip must not hide in dx);
    // the worst signal above the threshold leaves the reference set and the test repeats.
    const double w = 1.0 / (options_.phase_sigma_m * options_.phase_sigma_m);
    const double wp = 1.0 / (options_.displacement_prior_m * options_.displacement_prior_m);
    auto row = [&](size_t i) {
      Eigen::Vector4d a;
      a << 1.0, -signals[i].los_unit;
      return a;
    };
    Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    H.bottomRightCorner<3, 3>() = wp * Eigen::Matrix3d::Identity();
    std::vector<char> in(n, 0);
    for (int i : refs) {
      const Eigen::Vector4d a = row(i);
      H += w * a * a.transpose();
      g += w * a * dm[i];
      in[i] = 1;
    }
    int num_in = static_cast<int>(refs.size());
    // Residual (cycles) of signal i against the fit of the reference set without it.
    auto deleted = [&](size_t i) {
      const Eigen::Vector4d a = row(i);
      Eigen::Matrix4d Hi = H;
      Eigen::Vector4d gi = g;
      if (in[i]) {
        Hi -= w * a * a.transpose();
        gi -= w * a * dm[i];
      }
      const Eigen::Vector4d x = Hi.ldlt().solve(gi);
      return (dm[i] - a.dot(x)) / signals[i].wavelength_m;
    };
    while (num_in > options_.fit_min_signals) {
      int worst = -1;
      double worst_cycles = options_.threshold_cycles;
      for (int i : refs) {
        if (!in[i]) continue;
        const double r = std::abs(deleted(i));
        if (r > worst_cycles) {
          worst_cycles = r;
          worst = i;
        }
      }
      if (worst < 0) break;
      const Eigen::Vector4d a = row(worst);
      H -= w * a * a.transpose();
      g -= w * a * dm[worst];
      in[worst] = 0;
      --num_in;
    }
    const Eigen::Vector4d x = H.ldlt().solve(g);
    res.displacement_fitted = true;
    res.displacement_m = x.tail<3>();
    for (size_t i = 0; i < n; ++i) {
      if (res.undetermined[i]) continue;
      res.td_cycles[i] = deleted(i);
      res.td_slip[i] = std::abs(res.td_cycles[i]) > options_.threshold_cycles;
      res.num_td_slips += res.td_slip[i];
    }
  } else if (static_cast<int>(pool.size()) >= options_.min_satellites) {
    std::nth_element(pool.begin(), pool.begin() + pool.size() / 2, pool.end());
    double median = pool[pool.size() / 2];
    if (pool.size() % 2 == 0) {
      const double lower = *std::max_element(pool.begin(), pool.begin() + pool.size() / 2);
      median = 0.5 * (median + lower);
    }
    common = median;
    have_common = true;
  }
  if (have_common) {
    for (size_t i = 0; i < n; ++i) {
      if (res.undetermined[i]) continue;
      res.td_cycles[i] = (dm[i] - common) / signals[i].wavelength_m;
      res.td_slip[i] = std::abs(res.td_cycles[i]) > options_.threshold_cycles;
      res.num_td_slips += res.td_slip[i];
    }
  } else if (!res.displacement_fitted) {
    std::fill(res.undetermined.begin(), res.undetermined.end(), true);
  }
  for (size_t i = 0; i < n; ++i) {
    res.num_lli_slips += signals[i].lli_slip;
    res.slip[i] = signals[i].lli_slip || res.td_slip[i];
  }
  UpdateRanges(t, signals);
  return res;
}

void TdSlipDetector::UpdateRanges(GpsTime t, const std::vector<TdSignal>& signals) {
  for (const TdSignal& s : signals) {
    if (!(s.wavelength_m > 0) || !std::isfinite(s.sd_phase_cycles)) continue;
    previous_[s.key] = {t, s.wavelength_m * s.sd_phase_cycles - s.sd_range_m};
  }
}

}  // namespace canyon::tdla
