#include "sensors/gnss/gnss_receiver_sim.h"

#include <algorithm>
#include <cmath>

#include "core/geodesy.h"

namespace canyon::sensors {
namespace {

bool UsesSystem(const ReceiverParams& p, GnssSystem sys) {
  return std::any_of(p.signals.begin(), p.signals.end(),
                     [sys](const Signal& s) { return s.system == sys; });
}

double Round(double v, int decimals) {
  const double f = std::pow(10.0, decimals);
  return std::round(v * f) / f;
}

}  // namespace

GnssReceiverSim::GnssReceiverSim(const ReceiverParams& params, const EphemerisStore& eph,
                                 const AtmosphereTruth& atmosphere,
                                 const OrbitClockError& orbit_clock, uint64_t seed,
                                 const std::string& stream_name)
    : p_(params), eph_(eph), atmo_(atmosphere), orbit_clock_(orbit_clock),
      clock_(params.clock, DeriveSeed(seed, stream_name + "/clock")),
      locks_(params.lock, DeriveSeed(seed, stream_name + "/lock")),
      noise_(seed, stream_name + "/noise") {
  for (const SatId& s : eph.Satellites()) {
    if (UsesSystem(p_, s.system)) sats_.push_back(s);
  }
}

ObsEpoch GnssReceiverSim::Step(GpsTime t_tag, double dt_s, const AntennaMotion& motion,
                               const SignalEnvironment& env, std::vector<GnssTruthRow>* truth) {
  clock_.Step(dt_s);
  elapsed_s_ += dt_s;
  locks_.SetExtraSlipRatePerMin(p_.slip_storm.Active(elapsed_s_) ? p_.slip_storm.rate_per_min : 0.0);
  const double dtr = clock_.bias_s();
  const double dtr_dot = clock_.drift_s_per_s();
  const GpsTime t_true = t_tag.PlusSeconds(-dtr - p_.time_tag_offset_s);
  const AntennaState ant = motion(t_true);
  const Eigen::Vector3d pc = ant.p_ecef_m + ant.R_body_to_ecef * p_.antenna.pco_body_m;
  const Geodetic rcv_geo = EcefToGeodetic(pc);

  ObsEpoch epoch;
  epoch.time = t_tag;
  for (const SatId& sat : sats_) {
    auto g = ComputeSignalGeometry(eph_, sat, t_true, pc, ant.v_ecef_mps, nullptr, &orbit_clock_);
    if (!g || g->elevation_rad * kRadToDeg < p_.horizon_mask_deg) continue;
    SatObservation sat_obs{sat, {}};
    const double iono_l1 = atmo_.IonoDelayL1M(t_true, rcv_geo, g->azimuth_rad, g->elevation_rad);
    const double tropo = atmo_.TropoDelayM(t_true, rcv_geo, g->elevation_rad);
    const double el_deg = g->elevation_rad * kRadToDeg;
    const double pcv = p_.antenna.pcv_amplitude_m * std::pow(std::cos(g->elevation_rad), 2);
    const double sat_clock = g->sat.clock_bias_s + orbit_clock_.ClockErrorS(sat, g->t_transmit);
    for (const Signal& sig_cfg : p_.signals) {
      if (sig_cfg.system != sat.system) continue;
      const int channel = g->sat.glonass_channel;
      const double f = *CarrierFrequencyHz(sat.system, sig_cfg.band, channel);
      const double lambda = kSpeedOfLight / f;
      const KeplerEphemeris* kep = eph_.SelectKepler(sat, g->t_transmit, &sig_cfg);
      const double tgd = kep ? GroupDelayS(*kep, sig_cfg) : 0.0;
      const double iono = iono_l1 * (1575.42e6 / f) * (1575.42e6 / f);
      const Propagation prop = env.Paths(sat, pc, g->los_ecef, g->elevation_rad, lambda, t_true);
      const TrackingResponse resp =
          RespondToPaths(prop, kSpeedOfLight / ChipRateHz(sig_cfg), lambda,
                         p_.loops.correlator_spacing_chips);
      const double gain = p_.antenna.gain_at_horizon_db * std::pow((90.0 - el_deg) / 90.0, 2);
      double cn0 = p_.antenna.cn0_zenith_dbhz + gain + resp.cn0_change_db;
      if (p_.noise) cn0 += noise_.Normal(0.0, p_.antenna.cn0_noise_db);
      const LockUpdate lock = locks_.Update(sat, sig_cfg, dt_s, resp.receivable, cn0);

      GnssTruthRow row;
      row.time = t_tag;
      row.sat = sat;
      row.signal = sig_cfg;
      row.signal_class = resp.signal_class;
      row.excess_delay_m = resp.excess_delay_m;
      row.code_mp_m = resp.code_mp_m;
      row.phase_mp_m = resp.phase_mp_m;
      row.cn0_dbhz = cn0;
      row.el_deg = el_deg;
      row.az_deg = g->azimuth_rad * kRadToDeg;
      row.ambiguity = lock.ambiguity_cycles;
      row.slip = lock.slip;
      row.range_m = g->range_m + pcv;
      row.range_rate_mps = g->range_rate_mps;
      row.iono_m = iono;
      row.tropo_m = tropo;
      row.rcv_clock_s = dtr;
      row.sat_clock_s = sat_clock;
      row.group_delay_s = tgd;

      const bool code_ok = lock.code_tracked;
      row.tracked = code_ok;
      row.carrier = code_ok && lock.tracked;
      if (code_ok) {
        SignalObservation o;
        o.signal = sig_cfg;
        const double geo = g->range_m + pcv + kSpeedOfLight * (dtr - sat_clock);
        const double sigma_code = CodeNoiseSigmaM(cn0, kSpeedOfLight / ChipRateHz(sig_cfg), p_.loops);
        const double n_code = p_.noise ? noise_.Normal(0.0, sigma_code) : 0.0;
        o.pseudorange_m = geo + kSpeedOfLight * tgd + iono + tropo + resp.code_error_m + n_code;
        const double rate = g->range_rate_mps + kSpeedOfLight * (dtr_dot - g->sat.clock_drift_s_per_s);
        const double n_dop = p_.noise ? noise_.Normal(0.0, DopplerNoiseSigmaHz(cn0, p_.loops)) : 0.0;
        o.doppler_hz = -rate / lambda + n_dop;
        o.cn0_dbhz = Round(cn0, p_.cn0_decimals);
        if (lock.tracked) {
          const double n_ph = p_.noise ? noise_.Normal(0.0, PhaseNoiseSigmaCycles(cn0, p_.loops)) : 0.0;
          o.carrier_cycles = (geo - iono + tropo + resp.phase_error_m) / lambda +
                             static_cast<double>(lock.ambiguity_cycles) + n_ph;
          if (lock.new_lock || lock.slip_flagged) o.lli |= 1;
        }
        o.ssi = static_cast<uint8_t>(std::clamp(static_cast<int>(cn0 / 6.0), 1, 9));
        sat_obs.signals.push_back(o);
      }
      if (truth) truth->push_back(row);
    }
    if (!sat_obs.signals.empty()) epoch.sats.push_back(std::move(sat_obs));
  }
  return epoch;
}

}  // namespace canyon::sensors
