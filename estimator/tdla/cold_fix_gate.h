// The gate of a cold fix: the first fix after a float stretch, when fewer than
// min_fix_ambiguities of its pairs sit on a chain that a fix-and-hold prior still carries.
//
// Every wrong-fix episode of urban_canyon_1 (seeds 2 and 3, docs/tdla.md) began with such a
// fix, at a LAMBDA ratio of 3-5 and mostly an ADOP of 0.41-0.50 cycles, while the float sat
// 0.4-1 m off after a GNSS blackout; once accepted, the hold carried the wrong integers on.
// Correct cold fixes had ADOPs of 0.26-0.38. So a cold fix needs
//   - an ADOP of at most max_adop_cycles (the ADOP bounds the success rate, Teunissen 1997:
//     P_s <= (2 Phi(1 / (2 ADOP)) - 1)^n), and
//   - the same integers on the pairs it shares with the previous frame's candidate for
//     confirm_frames consecutive frames (an integer set that follows a drifting float changes
//     from frame to frame), and
//   - at least min_cold_ambiguities DD carrier pairs in its epoch (fixable or not: they all
//     shape the float), unless a fix was taken within recent_fix_s.
//     The ratio test's failure rate at a fixed critical value grows as the number of
//     ambiguities falls (Verhagen & Teunissen 2013, the fixed-failure-rate ratio test: the
//     critical value depends on n), and a float biased by code multipath makes that worse: a
//     common position error maps into integers that still fit each other when few pairs are
//     left beside the 3 position unknowns. Long after the last fix the float rests on the codes
//     alone; shortly after one it carries the fixed solution through the LIO. urban_canyon_2
//     seed 2 fixed wrongly from scratch in an epoch of 6 pairs 266 s after its last fix (ratio
//     3.66, ADOP 0.39, float 1.06 m off); the correct cold fixes that opened fixed stretches after
//     gaps of more than 3 s in the session-14 runs came in epochs of 8 or more pairs, and one of
//     5 pairs came 1.3 s after a fix (docs/tdla.md "Status (session 15)").
//     RTKLIB demo5 has the same kind of knob (pos2-minfixsats).
// A warm fix (held integers under it) passes at once. Not in the paper, which does not hold.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "core/gnss_time.h"

namespace canyon::tdla {

struct ColdFixOptions {
  int min_pairs = 4;  // fewer pairs on held chains: cold; as many shared to confirm
  int confirm_frames = 1;          // 1 = at once
  double max_adop_cycles = 1e9;    // no limit by default
  double max_frame_gap_s = 0.15;   // consecutive: candidates at most this far apart (10 Hz)
  int min_cold_ambiguities = 0;    // a cold fix needs this many pairs in its epoch (0: any)...
  double recent_fix_s = 5.0;       // ...unless a fix was taken at most this long before
};

struct FixCandidatePair {
  std::tuple<int, int, int> key;  // satellite index, master index, frequency slot
  int64_t integer = 0;
  bool on_held_chain = false;
};

class ColdFixGate {
 public:
  explicit ColdFixGate(const ColdFixOptions& options) : options_(options) {}
  // True when the fix may be taken: warm, or cold, large enough, within the ADOP limit and
  // confirmed.
  // epoch_pairs: the DD carrier pairs of the epoch, fixable or not.
  bool Accept(const std::vector<FixCandidatePair>& pairs, double adop_cycles, GpsTime t,
              int epoch_pairs);
  // Frames the current cold candidate has been repeated (0 = none waiting).
  int count() const { return count_; }
  // A fix was taken at t (any kind: warm, cold or on held chains).
  void NoteFix(GpsTime t) {
    last_fix_ = t;
    has_fix_ = true;
  }

 private:
  ColdFixOptions options_;
  std::map<std::tuple<int, int, int>, int64_t> integers_;
  GpsTime t_;
  int count_ = 0;
  GpsTime last_fix_;
  bool has_fix_ = false;
};

}  // namespace canyon::tdla
