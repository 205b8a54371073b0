// Carrier lock per (satellite, signal): the integer ambiguity of each lock, loss of lock and
// reacquisition (a new integer and the RINEX LLI bit), and cycle slips.
//
// Two loops with their own thresholds (docs/physics.md "Receiver"): the code loop (DLL/FLL,
// pseudorange and Doppler) acquires above `code_acquisition_cn0_dbhz` and tracks down to
// `code_tracking_cn0_dbhz`; the carrier loop (PLL, carrier phase) needs more: it locks above
// `acquisition_cn0_dbhz` and holds while C/N0 stays above `tracking_cn0_dbhz`, and only while
// the code is tracked. A blocked or too weak signal loses lock. (Re)acquisition of either loop
// needs the signal to stay above its acquisition threshold for `reacquisition_s`. Within a lock, cycle
// slips happen as a Poisson process whose rate grows as C/N0 falls towards the threshold; a
// slip adds a random non-zero integer and is flagged in the LLI with probability
// `slip_flag_probability` (receivers miss some). The truth record keeps every integer and slip.
#pragma once

#include <cstdint>
#include <map>
#include <utility>

#include "core/random.h"
#include "core/sat_id.h"
#include "core/signals.h"

namespace canyon::sensors {

struct LockParams {
  // Carrier (PLL) lock. Holding: the Costas PLL rule of thumb 3 sigma <= 45 deg (Kaplan &
  // Hegarty 2006, sec. 5.6.2) with the thermal jitter of our loop (Bn 10 Hz, T 20 ms) gives
  // 22.2 dB-Hz. Pull-in needs more: 28 dB-Hz (the real M8T files output carrier phase for
  // 1 % of their signals at 20-25 dB-Hz, 38 % at 25-30, 80 % at 30-35; docs/physics.md).
  double acquisition_cn0_dbhz = 28.0;
  double tracking_cn0_dbhz = 22.0;
  // Code (DLL/FLL) tracking: u-blox NEO/LEA-M8T data sheet (UBX-15025193) sensitivity,
  // tracking and reacquisition -160 dBm, hot start -157 dBm, converted with
  // C/N0 = P + 174 dBm/Hz - NF (2 dB, active patch antenna LNA): 12 and 15 dB-Hz.
  double code_acquisition_cn0_dbhz = 15.0;
  double code_tracking_cn0_dbhz = 12.0;
  double reacquisition_s = 1.0;
  double slip_rate_per_min_at_40dbhz = 0.0;  // open-sky slip rate
  double slip_rate_per_min_at_threshold = 2.0;  // near the tracking threshold
  double slip_flag_probability = 0.9;
  int64_t ambiguity_range = 1000000;  // integers drawn uniformly in [-range, range]
};

struct LockState {
  bool code_locked = false;
  double code_trackable_for_s = 0;  // time above the code acquisition threshold while unlocked
  bool locked = false;
  int64_t ambiguity_cycles = 0;  // the true integer of this receiver for this lock
  double trackable_for_s = 0;    // time the signal has been trackable while unlocked
  double locked_for_s = 0;
};

struct LockUpdate {
  bool code_tracked = false;  // pseudorange and Doppler are output this epoch
  bool tracked = false;  // carrier phase is output this epoch (implies code_tracked)
  bool new_lock = false; // first epoch of a lock: LLI bit 0
  bool slip = false;     // a cycle slip happened since the last epoch (truth)
  bool slip_flagged = false;
  int64_t ambiguity_cycles = 0;
};

class LockTracker {
 public:
  LockTracker(const LockParams& p, uint64_t seed, const char* stream_name = "gnss_lock");
  // Advances the lock of one signal by dt seconds given its current C/N0 (dB-Hz) or
  // `receivable = false` when no signal arrives at all.
  LockUpdate Update(const SatId& sat, const Signal& sig, double dt_s, bool receivable,
                    double cn0_dbhz);
  const LockParams& params() const { return p_; }
  // An extra slip rate on top of the C/N0 model for the following Updates (a slip storm,
  // docs/stress.md); 0 by default.
  void SetExtraSlipRatePerMin(double rate_per_min) { extra_slip_rate_per_min_ = rate_per_min; }

 private:
  LockParams p_;
  RandomStream rng_;
  double extra_slip_rate_per_min_ = 0.0;
  std::map<std::pair<SatId, Signal>, LockState> states_;
};

}  // namespace canyon::sensors
