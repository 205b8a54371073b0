// LiDAR/IMU-aided cycle-slip detection by triple difference (the paper's eqs. 16-17, after its
// ref. [40]), beside the receivers' LLI.
//
// At each epoch, with the rover position predicted by the LIO (IMU propagation + scan-to-map),
// each signal's single difference gives (metres)
//   m_i(t) = lambda_i psi_SD,i(t) - r_SD,i(t) = lambda_i N_SD,i + c (dt_r - dt_e) + noise,
// where r_SD is the modelled SD range at the predicted position. Its change between two epochs,
// dm_i = m_i(t) - m_i(t-1), is lambda_i times the SD cycle jump plus the receiver-clock change,
// common to all signals. The paper differences against the master (eq. 17: N_TD = N_DD,t -
// N_DD,t-1); we take the median of dm over the epoch's signals as that common reference, so a
// slip on the master does not flag every DD of its group:
//   N_TD,i = (dm_i - median_j dm_j) / lambda_i   (cycles),  slip when |N_TD,i| > threshold.
// A 1-cycle slip needs the predicted change of position good to a few centimetres along the
// line of sight, which the LIO gives and a code solution does not.
//
// When the LIO's velocity is wrong (a LiDAR-degenerate street: 1-2 m/s, i.e. 0.1-0.2 m between
// 10 Hz epochs), every satellite's dm carries -e_i . dx, different per line of sight, and the
// median test flags slips on most signals; the ambiguities restart and the carrier can no
// longer pull the state back. So with at least `fit_min_signals` reference signals the common
// term is the clock plus a displacement correction dx of the predicted position change,
//   dm_i = c - e_i . dx + lambda_i * slip_i,
// fitted by least squares with the prior |dx| ~ displacement_prior_m (the LIO's own accuracy
// pulls dx to 0 when the signals do not say otherwise); the signal with the largest residual
// above the threshold is removed and the fit repeated (slips are few). N_TD,i is the residual
// of that fit over lambda_i. NLOS-flagged signals (reference = false) and signals whose previous
// epoch is older than the others' (back after a gap: a longer interval's drift) are judged, not
// used in the fit.
// Signals without a previous epoch within max_gap_s, or epochs with fewer than min_satellites
// comparable signals, are `undetermined` (only the LLI judges them). Keys identify a signal
// (e.g. satellite index * 2 + frequency slot).
#pragma once

#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "core/gnss_time.h"
#include "estimator/tdla/tdla_options.h"

namespace canyon::tdla {

struct TdSignal {
  int key = 0;
  double sd_phase_cycles = 0.0;  // rover minus base
  double wavelength_m = 0.0;
  double sd_range_m = 0.0;       // modelled rover minus base range at the predicted position
  bool lli_slip = false;         // LLI bit 0 on rover or base
  Eigen::Vector3d los_unit = Eigen::Vector3d::Zero();  // rover -> satellite (any frame, one per epoch)
  bool reference = true;         // may define the common term (not NLOS-flagged)
};

struct TdSlipResult {
  std::vector<bool> slip;          // per input signal: LLI or triple difference
  std::vector<bool> td_slip;       // by the triple difference alone
  std::vector<bool> undetermined;  // no triple difference possible
  std::vector<double> td_cycles;   // N_TD (0 when undetermined)
  int num_td_slips = 0, num_lli_slips = 0;
  bool displacement_fitted = false;
  Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();  // dx of the fit (0 without)
};

// A DD ambiguity carried on from an earlier epoch (a link of eq. 15 or a master-change
// bridge) against the one the predicted state implies now (predicted - carried, cycles): true
// when they part by more than gate_m + gate_mps * gap_s along the line of sight, more than the
// prediction can drift over the gap. Unlike the triple difference it needs no other signal.
bool CarriedAmbiguityJumps(double predicted_minus_carried_cycles, double wavelength_m,
                           double gap_s, double gate_m, double gate_mps);

class TdSlipDetector {
 public:
  explicit TdSlipDetector(const TdSlipOptions& options) : options_(options) {}

  // Judges this epoch's signals and stores them as the previous epoch.
  TdSlipResult Detect(GpsTime t, const std::vector<TdSignal>& signals);

  // After the window optimisation: replace the stored SD ranges of epoch t by those at the
  // optimised position (a better reference for the next triple difference).
  void UpdateRanges(GpsTime t, const std::vector<TdSignal>& signals);

  void Reset() { previous_.clear(); }

 private:
  struct Previous {
    GpsTime t;
    double m_m = 0.0;  // lambda psi_SD - r_SD
  };
  TdSlipOptions options_;
  std::unordered_map<int, Previous> previous_;
};

}  // namespace canyon::tdla
