#include "estimator/tdla/tdla_options.h"

#include <cmath>

namespace canyon::tdla {
namespace {

bool Fail(std::string* why, const std::string& text) {
  if (why != nullptr) *why = text;
  return false;
}
bool Positive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

bool TdlaWeightOptions::IsValid(std::string* why) const {
  if (!Positive(code.sigma0_m)) return Fail(why, "weights.code.sigma0_m must be > 0");
  if (!(code.t_dbhz > code.f_dbhz)) return Fail(why, "weights.code: T must exceed F");
  if (!Positive(code.a_dbhz) || !Positive(code.a_big)) {
    return Fail(why, "weights.code: A and a must be > 0");
  }
  if (!Positive(code_to_phase_ratio)) return Fail(why, "weights.code_to_phase_ratio must be > 0");
  if (!Positive(doppler_to_code_ratio)) {
    return Fail(why, "weights.doppler_to_code_ratio must be > 0");
  }
  if (!Positive(ambiguity_to_phase_ratio)) {
    return Fail(why, "weights.ambiguity_to_phase_ratio must be > 0");
  }
  return true;
}

const char* VsMapName(VsMap map) {
  switch (map) {
    case VsMap::kNlos: return "nlos";
    case VsMap::kFixed: return "fixed";
    case VsMap::kLio: return "lio";
  }
  return "lio";
}

std::optional<VsMap> VsMapFromName(const std::string& name) {
  for (VsMap m : {VsMap::kNlos, VsMap::kFixed, VsMap::kLio}) {
    if (name == VsMapName(m)) return m;
  }
  return std::nullopt;
}

bool VsOptions::IsValid(std::string* why) const {
  if (points_per_keyframe < 0) return Fail(why, "vs.points_per_keyframe must be >= 0");
  if (!Positive(sigma_m)) return Fail(why, "vs.sigma_m must be > 0");
  if (!std::isfinite(vs_weight) || vs_weight < 0.0) return Fail(why, "vs_weight must be >= 0");
  if (plane_neighbours < 3) return Fail(why, "vs.plane_neighbours must be >= 3");
  if (fixed_map_keyframes < 1) return Fail(why, "vs.fixed_map_keyframes must be >= 1");
  if (!Positive(plane_max_distance_m)) return Fail(why, "vs.plane_max_distance_m must be > 0");
  if (!Positive(plane_max_deviation_m)) return Fail(why, "vs.plane_max_deviation_m must be > 0");
  return true;
}

bool NlosMapOptions::IsValid(std::string* why) const {
  if (window_keyframes < 1) return Fail(why, "nlos.window_keyframes must be >= 1");
  if (!Positive(step_m)) return Fail(why, "nlos.step_m must be > 0");
  if (!Positive(radius_m)) return Fail(why, "nlos.radius_m must be > 0");
  if (min_neighbours < 1) return Fail(why, "nlos.min_neighbours must be >= 1");
  if (!Positive(max_distance_m)) return Fail(why, "nlos.max_distance_m must be > 0");
  if (!std::isfinite(start_distance_m) || start_distance_m < 0 ||
      start_distance_m >= max_distance_m) {
    return Fail(why, "nlos.start_distance_m must be in [0, max_distance_m)");
  }
  if (!Positive(column_cell_m)) return Fail(why, "nlos.column_cell_m must be > 0");
  if (min_column_points < 1) return Fail(why, "nlos.min_column_points must be >= 1");
  if (!(top_ring_tolerance_deg >= 0 && top_ring_tolerance_deg < 10)) {
    return Fail(why, "nlos.top_ring_tolerance_deg must be in [0, 10)");
  }
  if (!std::isfinite(wall_min_height_m)) return Fail(why, "nlos.wall_min_height_m must be finite");
  if (!(cn0_margin_db >= 0 && cn0_margin_db < 60)) return Fail(why, "nlos.cn0_margin_db must be in [0, 60)");
  if (!(code_deweight_margin_db >= 0 && code_deweight_margin_db < 60)) {
    return Fail(why, "nlos.code_deweight_margin_db must be in [0, 60)");
  }
  if (!(code_deweight_factor >= 1 && code_deweight_factor <= 1e6)) {
    return Fail(why, "nlos.code_deweight_factor must be in [1, 1e6]");
  }
  if (!(cn0_only_margin_db >= 0 && cn0_only_margin_db < 60)) {
    return Fail(why, "nlos.cn0_only_margin_db must be in [0, 60)");
  }
  if (!(flag_hold_s >= 0 && flag_hold_s <= 60)) {
    return Fail(why, "nlos.flag_hold_s must be in [0, 60]");
  }
  if (!(cn0_template_percentile >= 0 && cn0_template_percentile <= 100)) {
    return Fail(why, "nlos.cn0_template_percentile must be in [0, 100]");
  }
  if (cn0_template_min_samples < 1) return Fail(why, "nlos.cn0_template_min_samples must be >= 1");
  return true;
}

bool TdSlipOptions::IsValid(std::string* why) const {
  if (!Positive(threshold_cycles)) return Fail(why, "td_slip.threshold_cycles must be > 0");
  if (!Positive(max_gap_s)) return Fail(why, "td_slip.max_gap_s must be > 0");
  if (min_satellites < 3) return Fail(why, "td_slip.min_satellites must be >= 3");
  if (fit_min_signals != 0 && fit_min_signals < 5) return Fail(why, "td_slip.fit_min_signals must be 0 (off) or >= 5");
  if (!Positive(displacement_prior_m)) return Fail(why, "td_slip.displacement_prior_m must be > 0");
  if (!Positive(phase_sigma_m)) return Fail(why, "td_slip.phase_sigma_m must be > 0");
  return true;
}

bool PoseGraphOptions::IsValid(std::string* why) const {
  if (!Positive(rel_translation_sigma_m) || !Positive(rel_rotation_sigma_rad)) {
    return Fail(why, "pose_graph: relative sigmas must be > 0");
  }
  if (!(abs_rotation_sigma_rad >= 0)) return Fail(why, "pose_graph.abs_rotation_sigma_rad must be >= 0");
  if (!Positive(fixed_sigma_m) || !Positive(float_sigma_floor_m)) {
    return Fail(why, "pose_graph: prior sigmas must be > 0");
  }
  if (max_iterations < 1) return Fail(why, "pose_graph.max_iterations must be >= 1");
  return true;
}

}  // namespace canyon::tdla
