// GNSS receiver options of a scene (`sensors.gnss` for the rover, `sensors.base` for the base
// station). Physical defaults and their sources: docs/physics.md.
//
// Body frame = IMU frame, UrbanNav convention: x right, y forward, z up (m).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config/yaml_reader.h"
#include "core/error.h"

namespace canyon::config {

// Receiver model shared by rover and base (each reads its own copy).
struct GnssReceiverConfig {
  // Signals by name (core/signals.h ParseSignalName): default GPS L1 C/A + BeiDou B1I.
  std::vector<std::string> signals = {"L1", "B1I"};
  bool noise = true;                 // false: noise-free observations (closed-form checks)
  double cn0_zenith_dbhz = 47.0;     // unobstructed C/N0 at zenith
  std::string clock_mode = "steered";  // steered | free | ms_jumps
  // Imperfections the estimator does not know (zero by default; urban scenes set them).
  Eigen::Vector3d pco_body_m{0.0, 0.0, 0.0};  // antenna phase-centre offset, body frame
  double pcv_amplitude_m = 0.0;               // PCV(el) = a cos(el)^2
  double time_tag_offset_s = 0.0;             // epoch tag minus true sampling instant
  double slip_rate_per_min_at_threshold = 2.0;  // cycle slips near the tracking threshold
  double slip_rate_per_min_open_sky = 0.0;      // cycle slips at 40 dB-Hz and above
  double slip_flag_probability = 0.9;           // share of slips flagged in the RINEX LLI
  // Loop thresholds (dB-Hz; sensors/gnss/lock_tracker.h, docs/physics.md "Receiver"): the
  // carrier (PLL) locks above acquisition and holds down to tracking; the code (DLL) likewise.
  double carrier_acquisition_cn0_dbhz = 28.0;
  double carrier_tracking_cn0_dbhz = 22.0;
  double code_acquisition_cn0_dbhz = 15.0;
  double code_tracking_cn0_dbhz = 12.0;
  // Stress knobs (docs/stress.md), all off by default.
  double elevation_mask_deg = 0.0;  // satellites below are neither tracked nor in the truth
  // Cycle-slip storm: an extra slip rate (per minute per tracked signal, on top of the C/N0
  // model) inside [start_s, start_s + duration_s) after the first epoch.
  double slip_storm_start_s = 0.0;
  double slip_storm_duration_s = 0.0;
  double slip_storm_rate_per_min = 0.0;
  // Receiver clock jumps: every clock_jump_interval_s (0 = never) the clock bias steps by
  // clock_jump_s (as a receiver re-aligning its time to whole milliseconds does).
  double clock_jump_interval_s = 0.0;
  double clock_jump_s = 1.0e-3;
};

// What the city does to the signals (`sensors.gnss.city`; sensors/gnss/city_environment.h,
// docs/physics.md "City effects"). Used for the rover and the base station.
struct GnssCityConfig {
  bool reflections = true;                 // specular facade reflections (image method)
  int max_bounces = 1;                     // 1, or 2 for double bounces (slower)
  bool diffraction = true;                 // knife-edge diffraction over the blocking edge
  double max_reflector_distance_m = 300.0;  // facades farther from the antenna are ignored
  double second_bounce_distance_m = 100.0;  // double bounces: both facades within this range
  bool ground_reflections = false;         // the street as a reflector (the car roof shields it)
  double lhcp_rejection_zenith_db = 10.0;  // antenna LHCP gain below RHCP at zenith
  double below_horizon_gain_db = -15.0;    // antenna gain for paths arriving from below
  double min_reflector_area_m2 = 1.0;      // smaller patches scatter rather than reflect
  // RMS height of the relief of concrete facades (joints, frames, recessed windows; glass and
  // vehicles are smooth): the specular amplitude falls by the Ament / Beckmann-Spizzichino
  // factor exp(-8 (pi sigma sin(psi) / lambda)^2) (docs/physics.md). 0 = smooth walls (the
  // default: no published facade value for Hong Kong was found).
  double facade_roughness_m = 0.0;
  int max_paths = 8;                       // strongest reflections kept per signal
  bool moving_vehicles = true;             // buses and trucks move, block and reflect
  bool IsValid(std::string* why) const;
};

struct GnssConfig {
  bool enabled = true;
  double rate_hz = 10.0;               // observation epochs per second
  std::string model = "ublox_m8t";     // receiver model name
  // Antenna phase centre in the body (IMU) frame: UrbanNav ANTENNA_T_IMU t = (0, 0.86, -0.31) m.
  Eigen::Vector3d lever_arm_body_m{0.0, 0.86, -0.31};
  GnssReceiverConfig receiver;
  // Satellites: "synthetic" (nominal constellations for any date) or "file" (a RINEX
  // navigation file; `${CANYON_DATA}` in the path expands to the shared data folder).
  std::string ephemeris = "file";
  std::string nav_file = "${CANYON_DATA}/real/urbannav_hk_2021_rinex_glio/hksc137c.nav";
  bool atmosphere_errors = true;  // true atmosphere differs from the broadcast models
  bool orbit_errors = true;       // broadcast orbit/clock errors (SISRE)
  GnssCityConfig city;           // sensors.gnss.city

  bool IsValid(std::string* why) const;
};

struct BaseStationConfig {
  bool enabled = true;
  double rate_hz = 10.0;
  std::string model = "ublox_m8t";
  // Antenna position in the scene's ENU frame (m): a few km from the origin, in open sky
  // (the paper's baselines were < 7 km).
  Eigen::Vector3d p_antenna_enu_m{3000.0, 1500.0, 15.0};
  // Error of the published coordinate (RINEX APPROX POSITION XYZ, meta.json) against the true
  // antenna position, ENU (m). Zero by default; urban scenes set a few cm.
  Eigen::Vector3d survey_error_enu_m{0.0, 0.0, 0.0};
  GnssReceiverConfig receiver;

  bool IsValid(std::string* why) const;
};

// Read `node` (the `sensors.gnss` / `sensors.base` map) into *out; unknown keys are errors.
Status ParseGnssConfig(YamlMap& node, GnssConfig* out);
Status ParseBaseStationConfig(YamlMap& node, BaseStationConfig* out);

}  // namespace canyon::config
