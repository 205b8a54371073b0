// Options of the 3DLA GNSS-RTK (Liu et al., the paper's Section III; docs/tdla.md), with the
// paper's defaults where it gives them.
//
// Weights (the paper's eq. 2 text): sigma_code from C/N0 and elevation (its ref. [41], our
// estimator/spp/code_weighting.h), sigma_phase = sigma_code / code_to_phase_ratio (500; the paper 100),
// sigma_Doppler = sigma_code * doppler_to_code_ratio (0.1; the paper 1; m/s on the range rate),
// sigma_N = sigma_phase (converted to cycles by the wavelength).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "estimator/spp/spp_options.h"

namespace canyon::tdla {

struct TdlaWeightOptions {
  CodeWeightingParams code;            // sigma_code^2 = sigma0^2 q(C/N0, el), per receiver
  bool single_difference_doubles = true;  // SD variance = 2 x receiver variance (rover + base)
  // sigma_code / sigma_phase. The paper: 100; ours 500 (session 16): the simulated receiver's
  // line-of-sight code and carrier errors (DLL / PLL thermal noise and the traced multipath)
  // have an rms ratio of 650-800, so the paper's ratio puts the DD sigma_phase at 2.6-6.4 cm,
  // 6-8 times the carrier's error, and through sigma_N the ambiguities random-walk by 0.14-0.34
  // cycles per epoch: urban_canyon_2 fixed 4.5-7.2 % with 100 and 12.7-23.6 % with 500, none
  // wrong; 1000, beyond the receiver's own ratio, fixed 20 % of its epochs wrongly
  // (docs/tdla.md, Weights; --phase-ratio).
  double code_to_phase_ratio = 500.0;
  // sigma_Doppler (m/s) / sigma_code (m). The paper: 1; ours 0.1 (session 11): with the
  // paper's 1 a wrong window velocity at the entry of a street the LiDAR cannot see along
  // ran urban_canyon_2 seed 2 to 91 m mean error, 2.9 m with 0.1 (docs/tdla.md, Weights).
  double doppler_to_code_ratio = 0.1;
  double ambiguity_to_phase_ratio = 1.0;  // sigma_N / sigma_phase (the paper: 1)
  bool IsValid(std::string* why) const;
};

// Which map the virtual satellites' planes come from (docs/tdla.md, "Virtual satellites").
enum class VsMap {
  kNlos,   // the sliding-window point-cloud map of nlos_map.h (the drift-free PCM when
           // corrected): the VS see the world antenna pose (map pose + offset), as in the paper
  kFixed,  // the same map built only from the keyframes whose GNSS solution was fixed
  kLio,    // the LIO's own local map (its scan-to-map matches): the VS see the map pose only
};

// "fixed", "lio", "nlos" (the --vs-map names, run.json's vs_map); nullopt for another name.
const char* VsMapName(VsMap map);
std::optional<VsMap> VsMapFromName(const std::string& name);

struct VsOptions {
  int points_per_keyframe = 200;  // the paper: 200 randomly selected virtual satellites
  double sigma_m = 0.05;          // point-to-plane sigma before balancing (m)
  double vs_weight = 1.0;         // --vs-weight: multiplies the balancing weight (Fig. 11: 0..2.5)
  uint64_t seed = 23;             // the random selection's stream
  VsMap map = VsMap::kFixed;      // --vs-map fixed | lio | nlos (docs/tdla.md: why fixed)
  // VsMap::kFixed: the fixed keyframes the map holds (the newest; --vs-map-keyframes).
  int fixed_map_keyframes = 60;
  // Plane of a VS on the NLOS map: the `plane_neighbours` nearest map points, all within
  // `plane_max_distance_m` of the feature and within `plane_max_deviation_m` of their fitted
  // plane (LOAM-style planarity check), else the feature gives no VS.
  int plane_neighbours = 5;
  double plane_max_distance_m = 1.0;
  double plane_max_deviation_m = 0.1;
  bool IsValid(std::string* why) const;
};

struct NlosMapOptions {
  int window_keyframes = 60;     // n_NL, the paper: about 250 m of road
  double step_m = 0.5;           // Delta d, step along the line of sight
  double radius_m = 0.6;         // Delta r, neighbour search radius
  int min_neighbours = 3;        // more than this many map points -> blocked
  double max_distance_m = 250.0; // search no further than this along the line of sight
  double start_distance_m = 1.5; // skip the vehicle's own points near the antenna
  double min_elevation_deg = 0.0;  // satellites below are not tested (all tracked ones above are,
                                   // also those below the estimator's elevation mask)
  double voxel_size_m = 0.3;     // per-keyframe voxel downsampling of the map (0 = off)
  // Our addition (not in the paper): open-topped wall columns. An HDL-32E sees at most
  // +10.7 deg above its horizon, so a facade 15 m away is in the map only up to ~3 m above the
  // sensor unless it was seen from far away; most NLOS lines of sight cross facades above
  // that. The map keeps, per column_cell_m x column_cell_m column, its highest point and
  // whether that point came from the LiDAR's top ring (its highest beam elevation, measured on
  // the sweeps, within top_ring_tolerance_deg): then the wall was cut by the field of view, not
  // seen to its top, and is taken to continue upwards. A line of sight above such a column's
  // highest point is blocked when the column holds at least min_column_points points and its
  // top is at least wall_min_height_m above the antenna. A column whose top was seen by a
  // lower beam (a roof edge with sky above it) blocks only up to that top.
  bool open_top_columns = true;
  double column_cell_m = 1.0;
  int min_column_points = 3;
  double top_ring_tolerance_deg = 0.7;
  double wall_min_height_m = 1.0;
  // A satellite blocked only above an open-topped column is NLOS when its C/N0 is also below
  // the line-of-sight template of its elevation minus cn0_margin_db (cn0_template.h: the
  // cn0_template_percentile of the map-clear signals, learned on the run; until a bin has
  // cn0_template_min_samples the map's guess alone decides). false: the guess alone.
  bool open_top_needs_low_cn0 = true;
  double cn0_margin_db = 6.0;
  // A satellite the map finds clear is NLOS when its C/N0 is more than this below the
  // template (the blocking wall lies outside the map: behind a corner, beyond the window);
  // 0 = off (the map's verdict alone, as the paper). --nlos-cn0-only-margin; 5 dB (session 13)
  // lifted urban_canyon_2 seed 1 and lost on seeds 2 and 3 (docs/tdla.md, session 13).
  double cn0_only_margin_db = 10.0;
  // A code whose C/N0 (or its master's) is more than this below the template keeps its
  // carrier but its DD code sigma grows by code_deweight_factor (0 = off, the default;
  // --code-cn0-margin): a reflection strong enough to fade the signal moves the code by metres
  // and the carrier by centimetres. 4 dB was measured in session 13 and not kept (docs/tdla.md).
  double code_deweight_margin_db = 0.0;
  double code_deweight_factor = 10.0;
  // Our addition: a satellite judged NLOS (by the map or the C/N0) stays NLOS for this long
  // after its last such epoch (0 = off, the default; the paper judges each epoch on its own).
  // At a facade's edge the verdict flickers with the antenna's error: a reflected master let
  // through for one epoch moved urban_canyon_2 seed 1 13 m across the street (t = 378.1 s).
  // 0.3 s took 40 % of the used NLOS signals out there but made 8.49 % of seed 2's fixes wrong
  // (docs/tdla.md, session 16): not the default.
  double flag_hold_s = 0.0;
  double cn0_template_percentile = 75.0;
  int cn0_template_min_samples = 20;
  bool cn0_template_non_decreasing = true;  // a bin's template >= every lower bin's
  bool IsValid(std::string* why) const;
};

struct TdSlipOptions {
  double threshold_cycles = 0.5;  // |N_TD| above this is a slip (the paper's N_TD^threshold)
  double max_gap_s = 2.0;         // no triple difference across longer gaps
  int min_satellites = 3;         // the common (clock) term needs a median over >= 3
  int fit_min_signals = 5;        // clock + displacement fit from this many reference signals (0: off)
  double displacement_prior_m = 0.05;  // sigma of the prior dx = 0 per epoch
  double phase_sigma_m = 0.01;    // TD carrier noise in the fit
  bool IsValid(std::string* why) const;
};

struct PoseGraphOptions {
  double rel_translation_sigma_m = 0.02;   // per relative LIO pose
  double rel_rotation_sigma_rad = 0.002;
  double abs_rotation_sigma_rad = 0.05;    // per node toward the LIO attitude (0 = off)
  double fixed_sigma_m = 0.02;             // position prior of a fixed epoch
  double float_sigma_floor_m = 0.05;       // float priors: max(sqrt(var), floor)
  int max_iterations = 50;
  int max_free_nodes = 0;                  // optimise only the newest N nodes (0 = all)
  bool IsValid(std::string* why) const;
};

}  // namespace canyon::tdla
