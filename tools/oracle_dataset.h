// `canyon oracle`: a copy of a simulated dataset whose rover RINEX is edited with the
// simulator's truth (truth/gnss.csv), for upper-bound ablations of an estimator: what would
// it do with perfect NLOS exclusion, or without code multipath on the line-of-sight signals?
// (docs/tdla.md "Status (session 14)"). Only the rover RINEX changes:
//   - drop_nlos: every signal of truth class `nlos` leaves (a satellite with no signal left
//     leaves the epoch);
//   - clean_codes: the pseudorange of a `los` or `multipath` signal loses its truth code_mp_m;
//   - clean_phases: its carrier loses phase_mp_m (metres, over the signal's wavelength).
// Truth rows are matched by satellite, band and epoch time (within 1 ms); a signal without a
// truth row is kept as it is. Everything else of the dataset (base, navigation, IMU, LiDAR,
// scene, truth, meta.json) is a symbolic link to the source, so the source must stay. The
// output holds oracle.json (the source, the options and the counts). The estimators never
// see the truth: this is the simulation side's tool (tools/ links sim and sensors).
#pragma once

#include <string>

#include "core/error.h"

namespace canyon::cli {

struct OracleOptions {
  std::string dataset;
  std::string out;
  bool drop_nlos = true;
  bool clean_codes = false;
  bool clean_phases = false;
};

struct OracleCounts {
  int epochs = 0;
  int signals_in = 0, signals_out = 0;
  int nlos_dropped = 0, codes_cleaned = 0, phases_cleaned = 0, without_truth = 0;
};

Result<OracleCounts> MakeOracleDataset(const OracleOptions& options);

}  // namespace canyon::cli
