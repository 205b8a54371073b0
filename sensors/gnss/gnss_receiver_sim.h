// One simulated GNSS receiver: observations per epoch from the true antenna motion, the true
// satellites and atmosphere, the environment's signal paths and the receiver model.
//
// Observation equations (RINEX conventions; every term is in the truth record or recoverable):
//   P = rho + c (dt_r - dt_s + TGD) + I + T + e_code(paths) + n_code
//   L = (rho + c (dt_r - dt_s) - I + T + e_phase(paths)) / lambda + N + n_phase     [cycles]
//   D = -(d/dt)(rho + c dt_r - c dt_s) / lambda + n_doppler                          [Hz]
// rho: geometric range from the antenna phase centre at the true sampling instant
// t = t_tag - dt_r - time_tag_offset to the satellite at transmission (Sagnac included);
// dt_s = broadcast clock (with relativity) + broadcast error; TGD per signal; I, T from
// AtmosphereTruth; N the integer of the current lock (LockTracker).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/ephemeris/ephemeris_store.h"
#include "core/observation.h"
#include "sensors/gnss/atmosphere_truth.h"
#include "sensors/gnss/lock_tracker.h"
#include "sensors/gnss/orbit_clock_error.h"
#include "sensors/gnss/receiver_clock.h"
#include "sensors/gnss/receiver_params.h"
#include "sensors/gnss/signal_geometry.h"
#include "sensors/gnss/signal_paths.h"

namespace canyon::sensors {

struct AntennaState {
  Eigen::Vector3d p_ecef_m = Eigen::Vector3d::Zero();   // antenna reference point
  Eigen::Vector3d v_ecef_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_body_to_ecef = Eigen::Matrix3d::Identity();
};
using AntennaMotion = std::function<AntennaState(GpsTime t_true)>;

// The environment: paths of a signal from a satellite (unit direction, ECEF) to an antenna.
class SignalEnvironment {
 public:
  virtual ~SignalEnvironment() = default;
  virtual Propagation Paths(const SatId& sat, const Eigen::Vector3d& rcv_ecef_m,
                            const Eigen::Vector3d& los_ecef, double elevation_rad,
                            double wavelength_m, GpsTime t) const = 0;
};

// Open sky: every satellite above the horizon arrives directly, nothing else.
class OpenSkyEnvironment : public SignalEnvironment {
 public:
  Propagation Paths(const SatId&, const Eigen::Vector3d&, const Eigen::Vector3d&, double el,
                    double, GpsTime) const override {
    Propagation p;
    p.direct_visible = el > 0;
    return p;
  }
};

// One truth row per satellite and signal above the horizon per epoch (truth/gnss.csv).
struct GnssTruthRow {
  GpsTime time;  // epoch tag
  SatId sat;
  Signal signal;
  SignalClass signal_class = SignalClass::kLos;
  double excess_delay_m = 0, code_mp_m = 0, phase_mp_m = 0;
  double cn0_dbhz = 0, el_deg = 0, az_deg = 0;
  int64_t ambiguity = 0;
  bool slip = false;
  bool tracked = false;  // the code loop tracks: pseudorange and Doppler are output
  bool carrier = false;  // the carrier loop is locked too: carrier phase is output
  // Components for closed-form checks.
  double range_m = 0, range_rate_mps = 0, iono_m = 0, tropo_m = 0;
  double rcv_clock_s = 0, sat_clock_s = 0, group_delay_s = 0;
};

class GnssReceiverSim {
 public:
  // `stream_name` names this receiver's random streams ("gnss_rover", "gnss_base").
  GnssReceiverSim(const ReceiverParams& params, const EphemerisStore& eph,
                  const AtmosphereTruth& atmosphere, const OrbitClockError& orbit_clock,
                  uint64_t seed, const std::string& stream_name);

  // Observations at epoch tag `t_tag`; appends truth rows. `dt_s` is the time since the
  // previous epoch (0 for the first).
  ObsEpoch Step(GpsTime t_tag, double dt_s, const AntennaMotion& motion,
                const SignalEnvironment& env, std::vector<GnssTruthRow>* truth);

  double clock_bias_s() const { return clock_.bias_s(); }
  double clock_drift_s_per_s() const { return clock_.drift_s_per_s(); }
  // Bias steps of the last Step (ms jumps and injected jumps, s).
  double clock_last_jump_s() const { return clock_.last_jump_s(); }

 private:
  ReceiverParams p_;
  const EphemerisStore& eph_;
  const AtmosphereTruth& atmo_;
  const OrbitClockError& orbit_clock_;
  ReceiverClock clock_;
  LockTracker locks_;
  RandomStream noise_;
  std::vector<SatId> sats_;
  double elapsed_s_ = 0.0;  // since the first epoch
};

}  // namespace canyon::sensors
