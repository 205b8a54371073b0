// Options of the conventional RTK filter (estimator/rtk/, docs/rtk.md), with RTKLIB's names.
//
// Defaults follow the RTKLIB 2.4.2 manual, Appendix C (rnx2rtkp/rtkpost options), and the
// settings of a kinematic fix-and-hold run (the paper's "RTK" row): pos1-elmask 15 deg,
// pos2-armode fix-and-hold, pos2-arthres 3.0, pos2-arlockcnt 0, pos2-arminfix 10,
// pos2-aroutcnt 5, pos2-maxage 30 s, pos2-slipthres 0.05 m, pos2-rejionno 30 m,
// stats-eratio1/2 100, stats-errphase 0.003 m, stats-errphaseel 0.003 m, stats-stdbias 30,
// stats-prnbias 1e-4, stats-prnaccelh/v 10 m/s^2 (with dynamics), VAR_POS 30^2 m^2 and
// VAR_HOLDAMB 0.001 cycle^2 (rtkpos.c constants).
#pragma once

#include <string>

#include "estimator/dd/dd_weighting.h"

namespace canyon {

enum class ArMode { kOff, kContinuous, kInstantaneous, kFixAndHold };

// Fault detection and exclusion on the SD code each epoch (sd_code_fde.h). RTKLIB's relpos has
// none (only the 30 m innovation gate, pos2-rejionno); in a city its float solution then
// carries the NLOS code errors into the ambiguities. Excluded satellites lose their code and
// carrier rows for the epoch and their ambiguities are reset.
struct RtkCodeFdeOptions {
  bool enabled = true;
  double alpha = 1e-3;     // false-alarm probability of the global chi-square test
  int max_exclusions = 8;  // satellites per epoch
  int min_redundancy = 2;  // rows minus unknowns kept while excluding
  // The test's code sigma is the weighting model's times this (the RTKLIB-style elevation
  // model, 0.3 m at zenith, describes open-sky noise; code multipath on LOS signals in a
  // street is metres).
  double sigma_scale = 1.0;
};

struct RtkOptions {
  // Signals and satellites.
  int num_frequencies = 2;           // 1: L1/E1/B1I only, 2: plus L2/E5b/B2I (pos1-frequency)
  bool use_gps = true, use_glonass = true, use_galileo = true, use_beidou = true;
  bool use_qzss = true;
  bool qzss_with_gps = true;         // QZSS in the GPS DD group (same frequencies and clock)
  double elevation_mask_deg = 15.0;  // pos1-elmask (rover and base)

  // Kinematics.
  bool dynamics = false;             // pos1-dynamics: position + velocity states
  double accel_sigma_h_mps2 = 10.0;  // stats-prnaccelh
  double accel_sigma_v_mps2 = 10.0;  // stats-prnaccelv
  double position_sigma_m = 30.0;    // sqrt(VAR_POS): prior of a reset position
  double velocity_sigma_mps = 10.0;  // prior of a reset velocity

  // Ambiguities.
  ArMode ar_mode = ArMode::kFixAndHold;
  double ratio_threshold = 3.0;      // pos2-arthres
  int min_lock_count = 0;            // pos2-arlockcnt: epochs of lock before fixing
  int min_fix_to_hold = 10;          // pos2-arminfix: consecutive fixes before holding
  double ar_elevation_mask_deg = 0;  // pos2-arelmask
  double hold_elevation_mask_deg = 0;  // pos2-elmaskhold
  int max_outage_epochs = 5;         // pos2-aroutcnt: reset an ambiguity after this outage
  bool glonass_ar = false;           // pos2-gloarmode
  bool beidou_ar = true;             // pos2-bdsarmode
  int min_ambiguities_to_fix = 2;    // RTKLIB accepts a fix of more than one DD ambiguity
  double initial_ambiguity_sigma_cycles = 30.0;  // stats-stdbias
  double ambiguity_process_noise_cycles = 1e-4;  // stats-prnbias (per sqrt(s))
  double hold_variance_cycles2 = 0.001;          // VAR_HOLDAMB
  // Post-fit test of a fixed solution: reject when a DD carrier residual exceeds this many
  // sigmas (0 = off, as RTKLIB 2.4.3, whose valpos() only warns).
  double fixed_residual_sigmas = 0.0;

  // Cycle slips and outliers.
  double slip_threshold_m = 0.05;             // pos2-slipthres (SD geometry-free jump)
  bool doppler_slip_check = true;             // single-frequency satellites only
  double doppler_slip_threshold_cycles = 5.0; // |phase jump - Doppler prediction|
  double doppler_slip_max_gap_s = 2.0;        // no Doppler check across longer gaps
  double max_innovation_m = 30.0;             // pos2-rejionno
  double max_age_s = 30.0;                    // pos2-maxage: base epoch age limit

  RtkCodeFdeOptions code_fde;
  DdWeightOptions weights;

  bool IsValid(std::string* why) const;
  bool UsesSystem(GnssSystem sys) const;
  bool ArEnabledFor(GnssSystem sys) const;
};

}  // namespace canyon
