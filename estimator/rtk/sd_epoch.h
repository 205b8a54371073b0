// One epoch's single-difference observations with their satellite states, built from the
// rover and base epochs (rover order, slot 0 then slot 1 per satellite), and the rover side of
// the range model, recomputed at each linearisation point.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/ephemeris/sat_state.h"
#include "core/observation.h"
#include "estimator/dd/sd_observation.h"
#include "estimator/rtk/rtk_options.h"
#include "estimator/rtk/signal_plan.h"

namespace canyon {

struct SdEpoch {
  GpsTime time;                     // rover epoch time
  GpsTime base_time;
  std::vector<SdObservation> obs;
  std::vector<SatState> rover_sat;  // per observation: satellite at the rover's transmit time
  std::vector<double> base_elevation_rad;
  std::vector<double> azimuth_rad;
  std::vector<std::string> carrier_code;  // RINEX code of the carrier used ("1C"), or empty  // at the rover (after UpdateRover)
  std::vector<bool> above_mask;     // rover and base elevation >= mask (after UpdateRover)
  std::vector<bool> excluded;       // by the code FDE this epoch (sd_code_fde.h); empty = none

  bool Excluded(size_t i) const { return i < excluded.size() && excluded[i]; }
};

// SD observations of the satellites both receivers see with usable ephemeris. The base
// ranges are modelled here from `p_base_ecef_m`; the rover ones by UpdateRover.
SdEpoch BuildSdEpoch(const ObsEpoch& rover, const ObsEpoch& base,
                     const std::map<SatId, SatState>& rover_states,
                     const std::map<SatId, SatState>& base_states,
                     const Eigen::Vector3d& p_base_ecef_m, const SignalPlan& plan,
                     const RtkOptions& options);

// Rover ranges, lines of sight, elevations, the mask and the SD variances at `p_rover`.
void UpdateRover(const Eigen::Vector3d& p_rover_ecef_m, const RtkOptions& options, SdEpoch* e);

}  // namespace canyon
