#include "core/config/gnss_config.h"

#include <cmath>

#include "core/signals.h"

namespace canyon::config {
namespace {

// The first stress knob out of range, as "key: message" ("" when all are fine).
std::string StressKeyError(const GnssReceiverConfig& r) {
  if (!(r.slip_flag_probability >= 0.0 && r.slip_flag_probability <= 1.0)) {
    return "slip_flag_probability: must be in [0, 1]";
  }
  if (!(r.elevation_mask_deg >= 0.0 && r.elevation_mask_deg <= 80.0)) {
    return "elevation_mask_deg: must be in [0, 80] deg";
  }
  if (!(r.slip_storm_start_s >= 0.0)) return "slip_storm_start_s: must be >= 0";
  if (!(r.slip_storm_duration_s >= 0.0)) return "slip_storm_duration_s: must be >= 0";
  if (!(r.slip_storm_rate_per_min >= 0.0 && r.slip_storm_rate_per_min <= 600.0)) {
    return "slip_storm_rate_per_min: must be in [0, 600] per minute";
  }
  if (!(r.clock_jump_interval_s == 0.0 || r.clock_jump_interval_s >= 0.1)) {
    return "clock_jump_interval_s: must be 0 (off) or >= 0.1 s";
  }
  if (!(std::abs(r.clock_jump_s) > 0.0 && std::abs(r.clock_jump_s) <= 0.1)) {
    return "clock_jump_s: must be non-zero and within +-0.1 s";
  }
  return "";
}

// The first loop threshold out of order, as "key: message" ("" when all are fine).
std::string ThresholdKeyError(const GnssReceiverConfig& r) {
  if (!(r.code_tracking_cn0_dbhz >= 0.0)) return "code_tracking_cn0_dbhz: must be >= 0 dB-Hz";
  if (!(r.code_acquisition_cn0_dbhz >= r.code_tracking_cn0_dbhz)) {
    return "code_acquisition_cn0_dbhz: must be >= code_tracking_cn0_dbhz";
  }
  if (!(r.carrier_tracking_cn0_dbhz >= r.code_tracking_cn0_dbhz)) {
    return "carrier_tracking_cn0_dbhz: must be >= code_tracking_cn0_dbhz";
  }
  if (!(r.carrier_acquisition_cn0_dbhz >= r.carrier_tracking_cn0_dbhz &&
        r.carrier_acquisition_cn0_dbhz <= 60.0)) {
    return "carrier_acquisition_cn0_dbhz: must be in [carrier_tracking_cn0_dbhz, 60] dB-Hz";
  }
  return "";
}

bool ReceiverValid(const GnssReceiverConfig& r, const std::string& prefix, std::string* why) {
  if (r.signals.empty()) {
    if (why) *why = prefix + ".signals must name at least one signal";
    return false;
  }
  for (const std::string& s : r.signals) {
    if (!ParseSignalName(s)) {
      if (why) *why = prefix + ".signals: unknown signal '" + s + "'";
      return false;
    }
  }
  if (r.clock_mode != "steered" && r.clock_mode != "free" && r.clock_mode != "ms_jumps") {
    if (why) *why = prefix + ".clock_mode must be steered, free or ms_jumps";
    return false;
  }
  if (!(r.cn0_zenith_dbhz >= 10 && r.cn0_zenith_dbhz <= 70)) {
    if (why) *why = prefix + ".cn0_zenith_dbhz must be in [10, 70]";
    return false;
  }
  if (const std::string key = ThresholdKeyError(r); !key.empty()) {
    if (why) *why = prefix + "." + key;
    return false;
  }
  if (r.pcv_amplitude_m < 0 || r.slip_rate_per_min_at_threshold < 0 ||
      r.slip_rate_per_min_open_sky < 0 || std::abs(r.time_tag_offset_s) > 1e-3) {
    if (why) *why = prefix + ": pcv, slip rates must be >= 0 and |time_tag_offset_s| <= 1 ms";
    return false;
  }
  if (const std::string key = StressKeyError(r); !key.empty()) {
    if (why) *why = prefix + "." + key;
    return false;
  }
  return true;
}

Status ParseReceiver(YamlMap& node, GnssReceiverConfig* r) {
  for (Status s : {node.Read("signals", &r->signals), node.Read("noise", &r->noise),
                   node.Read("cn0_zenith_dbhz", &r->cn0_zenith_dbhz),
                   node.Read("clock_mode", &r->clock_mode), node.Read("pco_body_m", &r->pco_body_m),
                   node.Read("pcv_amplitude_m", &r->pcv_amplitude_m),
                   node.Read("time_tag_offset_s", &r->time_tag_offset_s),
                   node.Read("slip_rate_per_min_at_threshold", &r->slip_rate_per_min_at_threshold),
                   node.Read("slip_rate_per_min_open_sky", &r->slip_rate_per_min_open_sky),
                   node.Read("slip_flag_probability", &r->slip_flag_probability),
                   node.Read("carrier_acquisition_cn0_dbhz", &r->carrier_acquisition_cn0_dbhz),
                   node.Read("carrier_tracking_cn0_dbhz", &r->carrier_tracking_cn0_dbhz),
                   node.Read("code_acquisition_cn0_dbhz", &r->code_acquisition_cn0_dbhz),
                   node.Read("code_tracking_cn0_dbhz", &r->code_tracking_cn0_dbhz),
                   node.Read("elevation_mask_deg", &r->elevation_mask_deg),
                   node.Read("slip_storm_start_s", &r->slip_storm_start_s),
                   node.Read("slip_storm_duration_s", &r->slip_storm_duration_s),
                   node.Read("slip_storm_rate_per_min", &r->slip_storm_rate_per_min),
                   node.Read("clock_jump_interval_s", &r->clock_jump_interval_s),
                   node.Read("clock_jump_s", &r->clock_jump_s)}) {
    if (!s.ok()) return s;
  }
  if (const std::string e = ThresholdKeyError(*r); !e.empty()) {
    const size_t colon = e.find(':');
    return node.ErrorAt(e.substr(0, colon), e.substr(colon + 2));
  }
  if (const std::string e = StressKeyError(*r); !e.empty()) {
    const size_t colon = e.find(':');
    return node.ErrorAt(e.substr(0, colon), e.substr(colon + 2));
  }
  for (const std::string& s : r->signals) {
    if (!ParseSignalName(s)) return node.ErrorAt("signals", "unknown signal '" + s + "'");
  }
  std::string why;
  if (!ReceiverValid(*r, "", &why)) return node.ErrorHere(why);
  return Status::Ok();
}

Status ParseCity(YamlMap& node, GnssCityConfig* c) {
  for (Status s : {node.Read("reflections", &c->reflections),
                   node.Read("max_bounces", &c->max_bounces),
                   node.Read("diffraction", &c->diffraction),
                   node.Read("max_reflector_distance_m", &c->max_reflector_distance_m),
                   node.Read("second_bounce_distance_m", &c->second_bounce_distance_m),
                   node.Read("ground_reflections", &c->ground_reflections),
                   node.Read("lhcp_rejection_zenith_db", &c->lhcp_rejection_zenith_db),
                   node.Read("below_horizon_gain_db", &c->below_horizon_gain_db),
                   node.Read("min_reflector_area_m2", &c->min_reflector_area_m2),
                   node.Read("max_paths", &c->max_paths),
                   node.Read("facade_roughness_m", &c->facade_roughness_m),
                   node.Read("moving_vehicles", &c->moving_vehicles)}) {
    if (!s.ok()) return s;
  }
  std::string why;
  if (!c->IsValid(&why)) return node.ErrorHere(why);
  return node.CheckNoUnknownKeys();
}

}  // namespace

bool GnssCityConfig::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (max_bounces < 1 || max_bounces > 2) return fail("max_bounces must be 1 or 2");
  if (!(max_reflector_distance_m > 0.0) || !(second_bounce_distance_m > 0.0)) {
    return fail("max_reflector_distance_m and second_bounce_distance_m must be positive");
  }
  if (!(lhcp_rejection_zenith_db >= 0.0 && lhcp_rejection_zenith_db <= 40.0)) {
    return fail("lhcp_rejection_zenith_db must be in [0, 40]");
  }
  if (!(below_horizon_gain_db <= 0.0 && below_horizon_gain_db >= -60.0)) {
    return fail("below_horizon_gain_db must be in [-60, 0]");
  }
  if (!(min_reflector_area_m2 >= 0.0)) return fail("min_reflector_area_m2 must be >= 0");
  if (max_paths < 1 || max_paths > 64) return fail("max_paths must be in [1, 64]");
  if (!(facade_roughness_m >= 0.0 && facade_roughness_m <= 0.5)) {
    return fail("facade_roughness_m must be in [0, 0.5] m");
  }
  return true;
}

bool GnssConfig::IsValid(std::string* why) const {
  if (!(rate_hz > 0.0 && rate_hz <= 100.0)) {
    if (why) *why = "sensors.gnss.rate_hz must be in (0, 100]";
    return false;
  }
  if (model.empty()) {
    if (why) *why = "sensors.gnss.model must not be empty";
    return false;
  }
  if (ephemeris != "file" && ephemeris != "synthetic") {
    if (why) *why = "sensors.gnss.ephemeris must be file or synthetic";
    return false;
  }
  if (!city.IsValid(why)) {
    if (why) *why = "sensors.gnss.city." + *why;
    return false;
  }
  return ReceiverValid(receiver, "sensors.gnss", why);
}

bool BaseStationConfig::IsValid(std::string* why) const {
  if (!(rate_hz > 0.0 && rate_hz <= 100.0)) {
    if (why) *why = "sensors.base.rate_hz must be in (0, 100]";
    return false;
  }
  if (model.empty()) {
    if (why) *why = "sensors.base.model must not be empty";
    return false;
  }
  return ReceiverValid(receiver, "sensors.base", why);
}

Status ParseGnssConfig(YamlMap& node, GnssConfig* out) {
  for (Status s : {node.Read("enabled", &out->enabled), node.Read("rate_hz", &out->rate_hz),
                   node.Read("model", &out->model),
                   node.Read("lever_arm_body_m", &out->lever_arm_body_m),
                   node.Read("ephemeris", &out->ephemeris), node.Read("nav_file", &out->nav_file),
                   node.Read("atmosphere_errors", &out->atmosphere_errors),
                   node.Read("orbit_errors", &out->orbit_errors)}) {
    if (!s.ok()) return s;
  }
  if (!(out->rate_hz > 0.0 && out->rate_hz <= 100.0)) {
    return node.ErrorAt("rate_hz", "must be in (0, 100] Hz");
  }
  if (out->ephemeris != "file" && out->ephemeris != "synthetic") {
    return node.ErrorAt("ephemeris", "must be 'file' or 'synthetic'");
  }
  if (Status s = ParseReceiver(node, &out->receiver); !s.ok()) return s;
  auto city = node.Child("city");
  if (!city.ok()) return city.error();
  if (city->has_value()) {
    if (Status s = ParseCity(**city, &out->city); !s.ok()) return s;
  }
  return node.CheckNoUnknownKeys();
}

Status ParseBaseStationConfig(YamlMap& node, BaseStationConfig* out) {
  for (Status s : {node.Read("enabled", &out->enabled), node.Read("rate_hz", &out->rate_hz),
                   node.Read("model", &out->model),
                   node.Read("p_antenna_enu_m", &out->p_antenna_enu_m),
                   node.Read("survey_error_enu_m", &out->survey_error_enu_m)}) {
    if (!s.ok()) return s;
  }
  if (!(out->rate_hz > 0.0 && out->rate_hz <= 100.0)) {
    return node.ErrorAt("rate_hz", "must be in (0, 100] Hz");
  }
  if (Status s = ParseReceiver(node, &out->receiver); !s.ok()) return s;
  return node.CheckNoUnknownKeys();
}

}  // namespace canyon::config
