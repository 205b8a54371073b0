// `canyon compare-real`: a simulated dataset beside a real receiver file (docs/urbannav.md,
// "Sim beside real"). Both are analysed the same way:
//   - at a common rate (default 1 Hz: the first epoch of every 1/rate bucket is kept), except
//     LLI slips, which are counted over every epoch (a per-minute rate does not depend on it);
//   - receiver position for elevations: the truth (sim: truth/trajectory.csv; real: --truth)
//     at the epoch, else our SPP fix of that epoch;
//   - C/N0 per satellite from its first signal with a C/N0 (GPS L1 C/A, BeiDou B1I for the
//     u-blox M8T), binned by elevation;
//   - tracked = satellites with a pseudorange in the epoch (all systems, and per system);
//   - slips: LLI bit 0 on a carrier phase, and loss of lock = a satellite's carrier present in
//     one analysed epoch and gone in the next;
//   - SPP: our SPP (default options) on the decimated file; per-epoch residual RMS, satellites
//     used and excluded, horizontal error against the truth when there is one;
//   - carrier arcs (CarrierArcsS) on the full file: what limits ambiguity resolution in a
//     canyon is how long a carrier stays continuous, and the two files' arcs are compared.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "core/observation.h"

namespace canyon::cli {

struct CompareRealOptions {
  std::string sim_dataset;
  std::string real_obs;
  std::vector<std::string> real_navs;
  std::string real_truth;   // optional
  std::string out_dir;
  double rate_hz = 1.0;
  double elevation_bin_deg = 10.0;
  std::string python = "/usr/bin/python3";
  std::string plot_script;  // "" = no plot
  bool IsValid(std::string* why) const;
};

struct CnrBin {
  double lo_deg = 0, hi_deg = 0;
  int count = 0;
  double mean = 0, p10 = 0, p50 = 0, p90 = 0;
};

struct ReceiverStats {
  std::string label;
  double duration_s = 0;
  int epochs = 0;                        // analysed (after decimation)
  std::vector<double> t_s;               // per analysed epoch, from the first
  std::vector<int> tracked, tracked_gps, tracked_bds;
  std::vector<CnrBin> cn0;
  int lli_slips = 0, loss_of_lock = 0;
  double lli_per_min = 0, lol_per_min = 0;
  int spp_solved = 0;
  std::vector<double> residual_rms_m;    // per analysed epoch (NaN without a fix)
  std::vector<int> used, excluded;
  std::vector<double> err2d_m;           // NaN without truth or fix
  int positions_from_truth = 0, positions_from_spp = 0;
  std::vector<double> carrier_arcs_s;    // CarrierArcsS at 1.5 / rate
};

struct CompareRealResult {
  ReceiverStats sim, real;
  std::vector<std::string> differences;  // the written list
  std::string markdown;                  // compare.md
  bool plotted = false;
  std::string plot_message;
};

// Percentile (0..100, linear interpolation) of the finite values; NaN when none.
double Percentile(std::vector<double> v, double p);

// The lengths (s) of the continuous carrier arcs of every satellite signal: an arc runs over
// consecutive epochs with the carrier present; it ends at LLI bit 0 (the new epoch opens the
// next arc) or when the carrier is absent longer than max_gap_s. Its length is last - first
// epoch plus the file's median epoch interval (one epoch = one interval). Order: by signal,
// then time.
std::vector<double> CarrierArcsS(const ObsData& obs, double max_gap_s);

Result<ReceiverStats> AnalyseReceiver(const std::string& label, const std::string& obs_path,
                                      const std::vector<std::string>& navs,
                                      const std::string& truth, const CompareRealOptions& opt);

Result<CompareRealResult> CompareReal(const CompareRealOptions& options);

}  // namespace canyon::cli
