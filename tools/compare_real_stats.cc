// Per-receiver statistics of `canyon compare-real` (tools/compare_real.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/ephemeris/ephemeris_store.h"
#include "core/evaluation/truth_track.h"
#include "core/geodesy.h"
#include "core/rinex/rinex_nav.h"
#include "core/rinex/rinex_obs.h"
#include "estimator/spp/spp_processor.h"
#include "tools/compare_real.h"

namespace canyon::cli {
namespace {

// The first epoch of every 1/rate bucket; LLI bits of the skipped epochs are not carried (slips
// are counted on the full file).
ObsData Decimate(const ObsData& in, double rate_hz) {
  ObsData out;
  out.header = in.header;
  int64_t last_bucket = -1;
  const double step_ns = 1e9 / rate_hz;
  for (const ObsEpoch& e : in.epochs) {
    // +0.5 ms: receiver tags a little before the full second (x.997) belong to that second.
    const int64_t bucket = static_cast<int64_t>(std::floor((e.time.ns() + 5e5) / step_ns));
    if (bucket == last_bucket) continue;
    last_bucket = bucket;
    out.epochs.push_back(e);
  }
  return out;
}

const SignalObservation* FirstWithCn0(const SatObservation& s) {
  for (const SignalObservation& o : s.signals) {
    if (o.has_cn0() && o.has_code()) return &o;
  }
  return nullptr;
}

}  // namespace

std::vector<double> CarrierArcsS(const ObsData& obs, double max_gap_s) {
  std::vector<double> dt;
  for (size_t k = 1; k < obs.epochs.size(); ++k) dt.push_back(obs.epochs[k].time - obs.epochs[k - 1].time);
  const double interval = dt.empty() ? 0.0 : Percentile(dt, 50);
  struct Open {
    GpsTime first, last;
  };
  std::map<std::pair<SatId, Signal>, Open> open;
  std::map<std::pair<SatId, Signal>, std::vector<double>> arcs;
  auto close = [&](const std::pair<SatId, Signal>& key, const Open& a) {
    arcs[key].push_back(a.last - a.first + interval);
  };
  for (const ObsEpoch& e : obs.epochs) {
    for (const SatObservation& s : e.sats) {
      for (const SignalObservation& o : s.signals) {
        if (!o.has_carrier()) continue;
        const std::pair<SatId, Signal> key{s.sat, o.signal};
        auto it = open.find(key);
        if (it != open.end() && ((o.lli & 1) || e.time - it->second.last > max_gap_s)) {
          close(key, it->second);
          open.erase(it);
          it = open.end();
        }
        if (it == open.end()) {
          open[key] = {e.time, e.time};
        } else {
          it->second.last = e.time;
        }
      }
    }
  }
  for (const auto& [key, a] : open) close(key, a);
  std::vector<double> out;
  for (const auto& [key, v] : arcs) out.insert(out.end(), v.begin(), v.end());
  return out;
}

double Percentile(std::vector<double> v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double k = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(k));
  const size_t j = std::min(v.size() - 1, i + 1);
  return v[i] + (k - static_cast<double>(i)) * (v[j] - v[i]);
}

Result<ReceiverStats> AnalyseReceiver(const std::string& label, const std::string& obs_path,
                                      const std::vector<std::string>& navs,
                                      const std::string& truth_path,
                                      const CompareRealOptions& opt) {
  Result<ObsData> full = ReadRinexObs(obs_path);
  if (!full) return full.error();
  if (full->epochs.size() < 2) return BadInput("fewer than 2 observation epochs", obs_path);
  EphemerisStore eph;
  for (const std::string& n : navs) {
    Result<NavData> nav = ReadRinexNav(n);
    if (!nav) return nav.error();
    eph.Add(*nav);
  }
  std::optional<TruthTrack> truth;
  if (!truth_path.empty()) {
    Result<TruthTrack> t = LoadTruthTrack(truth_path);
    if (!t) return t.error();
    truth = std::move(t).value();
  }
  ReceiverStats st;
  st.label = label;
  st.duration_s = full->epochs.back().time - full->epochs.front().time;
  for (const ObsEpoch& e : full->epochs) {
    for (const SatObservation& s : e.sats) {
      for (const SignalObservation& o : s.signals) {
        if (o.has_carrier() && (o.lli & 1)) ++st.lli_slips;
      }
    }
  }
  st.carrier_arcs_s = CarrierArcsS(*full, 1.5 / opt.rate_hz);
  const ObsData obs = Decimate(*full, opt.rate_hz);
  st.epochs = static_cast<int>(obs.epochs.size());
  SppOptions sopt;
  const std::vector<SppEpochResult> spp = RunSpp(obs, eph, sopt);

  const int nbins = static_cast<int>(std::ceil(90.0 / opt.elevation_bin_deg));
  std::vector<std::vector<double>> bins(nbins);
  std::set<std::pair<SatId, Signal>> carrier_prev;
  const GpsTime t0 = obs.epochs.front().time;
  for (size_t k = 0; k < obs.epochs.size(); ++k) {
    const ObsEpoch& e = obs.epochs[k];
    st.t_s.push_back(e.time - t0);
    int n = 0, ng = 0, nc = 0;
    std::set<std::pair<SatId, Signal>> carrier_now;
    for (const SatObservation& s : e.sats) {
      bool code = false;
      for (const SignalObservation& o : s.signals) {
        code = code || o.has_code();
        if (o.has_carrier()) carrier_now.insert({s.sat, o.signal});
      }
      if (!code) continue;
      ++n;
      ng += s.sat.system == GnssSystem::kGps;
      nc += s.sat.system == GnssSystem::kBeidou;
    }
    for (const auto& p : carrier_prev) st.loss_of_lock += carrier_now.count(p) == 0;
    carrier_prev = std::move(carrier_now);
    st.tracked.push_back(n);
    st.tracked_gps.push_back(ng);
    st.tracked_bds.push_back(nc);

    const SppEpochResult& r = spp[k];
    st.spp_solved += r.valid;
    st.residual_rms_m.push_back(r.valid ? r.residual_rms_m : std::nan(""));
    st.used.push_back(r.valid ? static_cast<int>(r.used.size()) : 0);
    st.excluded.push_back(r.valid ? static_cast<int>(r.excluded.size()) : 0);
    std::optional<Eigen::Vector3d> p_truth;
    if (truth) p_truth = TruthAt(*truth, r.valid ? r.solution_time : e.time, 0.005, 1.5);
    if (!p_truth && truth) p_truth = TruthAt(*truth, e.time, 0.005, 1.5);
    double err2d = std::nan("");
    if (p_truth && r.valid) {
      const LocalFrame f = LocalFrame::FromEcef(*p_truth);
      err2d = f.EcefToEnu(r.pos_ecef_m).head<2>().norm();
    }
    st.err2d_m.push_back(err2d);
    std::optional<Eigen::Vector3d> rcv = p_truth;
    if (rcv) {
      ++st.positions_from_truth;
    } else if (r.valid) {
      rcv = r.pos_ecef_m;
      ++st.positions_from_spp;
    }
    if (!rcv) continue;
    for (const SatObservation& s : e.sats) {
      const SignalObservation* o = FirstWithCn0(s);
      if (o == nullptr) continue;
      const auto sat = eph.ComputeForPseudorange(s.sat, e.time, o->pseudorange_m);
      if (!sat) continue;
      double az = 0, el = 0;
      AzimuthElevation(*rcv, sat->pos_ecef_m, &az, &el);
      const double el_deg = el * kRadToDeg;
      if (el_deg < 0) continue;
      const int b = std::min(nbins - 1, static_cast<int>(el_deg / opt.elevation_bin_deg));
      bins[b].push_back(o->cn0_dbhz);
    }
  }
  for (int b = 0; b < nbins; ++b) {
    CnrBin c;
    c.lo_deg = b * opt.elevation_bin_deg;
    c.hi_deg = std::min(90.0, (b + 1) * opt.elevation_bin_deg);
    c.count = static_cast<int>(bins[b].size());
    if (c.count > 0) {
      double sum = 0;
      for (double v : bins[b]) sum += v;
      c.mean = sum / c.count;
      c.p10 = Percentile(bins[b], 10);
      c.p50 = Percentile(bins[b], 50);
      c.p90 = Percentile(bins[b], 90);
    }
    st.cn0.push_back(c);
  }
  const double minutes = std::max(1e-9, st.duration_s / 60.0);
  st.lli_per_min = st.lli_slips / minutes;
  st.lol_per_min = st.loss_of_lock / minutes;
  return st;
}

}  // namespace canyon::cli
