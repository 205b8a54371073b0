#include "sensors/gnss/gnss_run.h"

#include <cstdlib>
#include <filesystem>

#include <Eigen/Geometry>

#include "core/geodesy.h"
#include "core/rinex/rinex_nav.h"
#include "core/version.h"
#include "sensors/gnss/atmosphere_truth.h"
#include "sensors/gnss/orbit_clock_error.h"
#include "sensors/gnss/synthetic_constellation.h"

namespace canyon::sensors {
namespace fs = std::filesystem;
namespace {

std::string DataRoot(const std::string& base_dir) {
  if (const char* env = std::getenv("CANYON_DATA"); env && *env) return env;
  std::error_code ec;
  if (!base_dir.empty()) {
    const fs::path p = fs::path(base_dir) / ".." / ".." / ".." / "shared" / "data";
    if (fs::exists(p, ec)) return fs::weakly_canonical(p, ec).string();
  }
  // The default: ../shared/data resolved against the source tree (not the working folder).
  const fs::path beside_source = fs::path(kSourceDir) / ".." / "shared" / "data";
  if (fs::exists(beside_source, ec)) return beside_source.lexically_normal().string();
  return (fs::current_path(ec) / ".." / "shared" / "data").lexically_normal().string();
}

std::string ExpandPath(const std::string& path, const std::string& base_dir) {
  std::string p = path;
  const std::string key = "${CANYON_DATA}";
  if (const size_t i = p.find(key); i != std::string::npos) p.replace(i, key.size(), DataRoot(base_dir));
  if (fs::path(p).is_relative() && !base_dir.empty()) p = (fs::path(base_dir) / p).string();
  return p;
}

std::vector<GnssSystem> Systems(const std::vector<Signal>& signals) {
  std::vector<GnssSystem> out;
  for (const Signal& s : signals) {
    if (std::find(out.begin(), out.end(), s.system) == out.end()) out.push_back(s.system);
  }
  return out;
}

ObsHeader MakeHeader(const std::string& marker, const ReceiverParams& p,
                     const Eigen::Vector3d& approx_ecef, double interval_s, GpsTime first) {
  ObsHeader h;
  h.version = 3.04;
  h.program = std::string("canyon ") + kVersion;
  h.run_by = "canyon simulate";
  h.marker_name = marker;
  h.receiver_type = "CANYON-SIM-M8T";
  h.antenna_type = "CANYON-PATCH";
  h.approx_position_ecef_m = approx_ecef;
  h.interval_s = interval_s;
  h.time_of_first_obs = first;
  h.leap_seconds = LeapSecondsAtGps(first);
  for (const Signal& s : p.signals) {
    auto& types = h.obs_types[SystemLetter(s.system)];
    for (char k : {'C', 'L', 'D', 'S'}) types.push_back(std::string(1, k) + s.Code());
  }
  return h;
}

// Epoch tags on a grid of the given rate from start; count covering the duration.
int EpochCount(double duration_s, double rate_hz) {
  return static_cast<int>(std::floor(duration_s * rate_hz + 1e-9)) + 1;
}

}  // namespace

Result<NavData> LoadSceneNavigation(const config::SceneConfig& scene, double duration_s) {
  const config::GnssConfig& g = scene.sensors.gnss;
  auto params = MakeReceiverParams(g.receiver);
  if (!params.ok()) return params.error();
  const GpsTime start = scene.start_time.ToGpsTime();
  NavData nav;
  if (g.ephemeris == "synthetic") {
    SyntheticConstellationOptions opt;
    opt.systems = Systems(params->signals);
    opt.start = start;
    opt.duration_s = duration_s;
    opt.seed = scene.seeds.gnss;
    nav = MakeSyntheticNavigation(opt);
  } else {
    const std::string path = ExpandPath(g.nav_file, scene.base_dir);
    auto read = ReadRinexNav(path);
    if (!read.ok()) {
      Error e = read.error();
      e.message += " (sensors.gnss.nav_file; set CANYON_DATA or use ephemeris: synthetic)";
      return e;
    }
    nav = std::move(read).value();
  }
  // Coverage: every configured system needs satellites with ephemeris over the whole span.
  EphemerisStore store(nav);
  for (GnssSystem sys : Systems(params->signals)) {
    for (double t : {0.0, duration_s}) {
      int usable = 0;
      for (const SatId& s : store.Satellites()) {
        if (s.system == sys && store.Compute(s, start.PlusSeconds(t))) ++usable;
      }
      if (usable < 4) {
        return BadInput("navigation data has no usable " + SystemName(sys) + " ephemeris at " +
                            start.PlusSeconds(t).ToString() + " GPST (" + std::to_string(usable) +
                            " satellites)",
                        scene.source_file, 0, "sensors.gnss.nav_file");
      }
    }
  }
  return nav;
}

Result<ReceiverParams> MakeReceiverParams(const config::GnssReceiverConfig& c) {
  ReceiverParams p;
  p.signals.clear();
  for (const std::string& name : c.signals) {
    const auto s = ParseSignalName(name);
    if (!s) return BadInput("unknown signal '" + name + "'", {}, 0, "signals");
    p.signals.push_back(*s);
  }
  p.noise = c.noise;
  p.antenna.cn0_zenith_dbhz = c.cn0_zenith_dbhz;
  p.antenna.pco_body_m = c.pco_body_m;
  p.antenna.pcv_amplitude_m = c.pcv_amplitude_m;
  p.time_tag_offset_s = c.time_tag_offset_s;
  p.lock.slip_rate_per_min_at_threshold = c.slip_rate_per_min_at_threshold;
  p.lock.slip_rate_per_min_at_40dbhz = c.slip_rate_per_min_open_sky;
  p.lock.slip_flag_probability = c.slip_flag_probability;
  p.lock.acquisition_cn0_dbhz = c.carrier_acquisition_cn0_dbhz;
  p.lock.tracking_cn0_dbhz = c.carrier_tracking_cn0_dbhz;
  p.lock.code_acquisition_cn0_dbhz = c.code_acquisition_cn0_dbhz;
  p.lock.code_tracking_cn0_dbhz = c.code_tracking_cn0_dbhz;
  p.horizon_mask_deg = c.elevation_mask_deg;
  p.slip_storm.start_s = c.slip_storm_start_s;
  p.slip_storm.duration_s = c.slip_storm_duration_s;
  p.slip_storm.rate_per_min = c.slip_storm_rate_per_min;
  p.clock.jump_interval_s = c.clock_jump_interval_s;
  p.clock.jump_s = c.clock_jump_s;
  if (c.clock_mode == "free") p.clock.mode = ClockMode::kFree;
  else if (c.clock_mode == "ms_jumps") p.clock.mode = ClockMode::kMsJumps;
  else p.clock.mode = ClockMode::kSteered;
  std::string why;
  if (!p.IsValid(&why)) return BadInput(why, {}, 0, "sensors.gnss");
  return p;
}

Result<GnssRunOutput> RunGnss(const config::SceneConfig& scene, const sim::Trajectory& trajectory,
                              double duration_s, NavData nav,
                              const SignalEnvironment& rover_env,
                              const SignalEnvironment& base_env) {
  const config::GnssConfig& gc = scene.sensors.gnss;
  const config::BaseStationConfig& bc = scene.sensors.base;
  auto rover_p = MakeReceiverParams(gc.receiver);
  if (!rover_p.ok()) return rover_p.error();
  auto base_p = MakeReceiverParams(bc.receiver);
  if (!base_p.ok()) return base_p.error();

  GnssRunOutput out;
  out.nav = std::move(nav);
  const EphemerisStore eph(out.nav);
  const LocalFrame& frame = trajectory.frame();
  AtmosphereTruthParams atmo_p;
  atmo_p.enabled = gc.atmosphere_errors;
  const AtmosphereTruth atmo(atmo_p, scene.seeds.gnss, frame.origin(),
                                      out.nav.header.gps_klobuchar, out.nav.header.bds_klobuchar);
  OrbitClockErrorParams oc_p;
  oc_p.enabled = gc.orbit_errors;
  const OrbitClockError orbit_clock(oc_p, scene.seeds.gnss);
  const GpsTime start = scene.start_time.ToGpsTime();

  // Rover: antenna = body + R lever arm, velocity with the rotation term.
  const Eigen::Vector3d lever = gc.lever_arm_body_m;
  const AntennaMotion rover_motion = [&](GpsTime t) {
    const TrajectorySample s = trajectory.At(t - start);
    const Eigen::Matrix3d R = s.q_body_to_enu.toRotationMatrix();
    const Eigen::Vector3d p_enu = s.p_enu_m + R * lever;
    const Eigen::Vector3d v_enu = s.v_enu_mps + R * s.w_body_radps.cross(lever);
    AntennaState a;
    a.p_ecef_m = frame.EnuToEcef(p_enu);
    a.v_ecef_mps = frame.VelEnuToEcef(v_enu);
    a.R_body_to_ecef = frame.R_enu_to_ecef() * R;
    return a;
  };
  out.base_true_ecef_m = frame.EnuToEcef(bc.p_antenna_enu_m);
  out.base_published_ecef_m = out.base_true_ecef_m + frame.R_enu_to_ecef() * bc.survey_error_enu_m;
  const Eigen::Vector3d base_ecef = out.base_true_ecef_m;
  const Eigen::Matrix3d R_base = frame.R_enu_to_ecef();
  const AntennaMotion base_motion = [base_ecef, R_base](GpsTime) {
    AntennaState a;
    a.p_ecef_m = base_ecef;
    a.R_body_to_ecef = R_base;
    return a;
  };

  if (gc.enabled) {
    GnssReceiverSim rover(*rover_p, eph, atmo, orbit_clock, scene.seeds.gnss, "gnss_rover");
    const int n = EpochCount(duration_s, gc.rate_hz);
    out.rover.header = MakeHeader("ROVER", *rover_p, rover_motion(start).p_ecef_m, 1.0 / gc.rate_hz, start);
    if (out.rover.header.obs_types.count('R')) out.rover.header.glonass_channels = GlonassChannels(out.nav);
    out.rover.epochs.reserve(n);
    for (int k = 0; k < n; ++k) {
      const GpsTime t = start.PlusNs(static_cast<int64_t>(std::llround(k * 1e9 / gc.rate_hz)));
      out.rover.epochs.push_back(rover.Step(t, k ? 1.0 / gc.rate_hz : 0.0, rover_motion, rover_env,
                                            &out.rover_truth));
      out.rover_clock.push_back({t, rover.clock_bias_s(), rover.clock_drift_s_per_s(),
                                 rover.clock_last_jump_s()});
    }
  }
  if (bc.enabled) {
    GnssReceiverSim base(*base_p, eph, atmo, orbit_clock, scene.seeds.base, "gnss_base");
    const int n = EpochCount(duration_s, bc.rate_hz);
    out.base.header = MakeHeader("BASE", *base_p, out.base_published_ecef_m, 1.0 / bc.rate_hz, start);
    if (out.base.header.obs_types.count('R')) out.base.header.glonass_channels = GlonassChannels(out.nav);
    out.base.epochs.reserve(n);
    for (int k = 0; k < n; ++k) {
      const GpsTime t = start.PlusNs(static_cast<int64_t>(std::llround(k * 1e9 / bc.rate_hz)));
      out.base.epochs.push_back(base.Step(t, k ? 1.0 / bc.rate_hz : 0.0, base_motion, base_env,
                                          &out.base_truth));
      out.base_clock.push_back({t, base.clock_bias_s(), base.clock_drift_s_per_s(),
                                base.clock_last_jump_s()});
    }
  }
  return out;
}

}  // namespace canyon::sensors
