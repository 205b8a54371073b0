// Double-difference pairs: per DD group (system) and frequency, the usable satellite with the
// highest elevation at the rover is the master w (the paper's eqs. 5-8); every other usable
// satellite s of the group forms one pair (s, w).
//
// QZSS shares GPS's frequencies and receiver clock; with `qzss_with_gps` it joins the GPS group
// (as RTKLIB 2.4.3 does), otherwise it has its own master.
#pragma once

#include <vector>

#include "estimator/dd/sd_observation.h"

namespace canyon {

struct DdPair {
  int sat = -1;     // index of s in the SdObservation list
  int master = -1;  // index of w
};

// The DD group of a system (0..kNumSystems-1).
int DdGroup(GnssSystem system, bool qzss_with_gps);

// Pairs for the observations with usable[i] == true, grouped by (group, frequency), ordered by
// group, frequency, then observation index. Ties in elevation go to the lower index.
std::vector<DdPair> FormDdPairs(const std::vector<SdObservation>& obs,
                                const std::vector<bool>& usable, bool qzss_with_gps);

// The same with a sticky master: a usable observation with preferred[i] (the group's previous
// master) counts hysteresis_rad higher in the choice, so it stays the master until it is lost
// or another one is more than that higher. Estimators that keep one ambiguity state per DD
// pair lose every chain of a group when its master changes.
std::vector<DdPair> FormDdPairs(const std::vector<SdObservation>& obs,
                                const std::vector<bool>& usable, bool qzss_with_gps,
                                const std::vector<bool>& preferred, double hysteresis_rad);

// Index of the master of each observation (-1 when it is in no pair; a master maps to itself).
std::vector<int> MasterOf(const std::vector<DdPair>& pairs, int num_obs);

}  // namespace canyon
