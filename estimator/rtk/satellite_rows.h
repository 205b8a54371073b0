// One satellites.csv row (core/evaluation/satellites_csv.h) from an RTK-style satellite record:
// the rows `-m rtk` and the 3DLA methods write are filled here, once.
#pragma once

#include "core/evaluation/satellites_csv.h"
#include "estimator/rtk/rtk_solution.h"

namespace canyon {

inline SatelliteRow ToSatelliteRow(GpsTime t, const RtkSatRecord& r) {
  SatelliteRow row;
  row.time = t;
  row.sat = r.sat;
  row.used = r.used;
  row.nlos_flag = r.nlos_flag;
  row.fixed_ambiguity = r.fixed_ambiguity;
  row.master = r.master;
  row.signal = r.signal;
  row.azimuth_deg = r.azimuth_deg;
  row.elevation_deg = r.elevation_deg;
  return row;
}

}  // namespace canyon
