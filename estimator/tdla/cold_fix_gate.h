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
//     from frame to frame).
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
};

struct FixCandidatePair {
  std::tuple<int, int, int> key;  // satellite index, master index, frequency slot
  int64_t integer = 0;
  bool on_held_chain = false;
};

class ColdFixGate {
 public:
  explicit ColdFixGate(const ColdFixOptions& options) : options_(options) {}
  // True when the fix may be taken: warm, or cold and within the ADOP limit and confirmed.
  bool Accept(const std::vector<FixCandidatePair>& pairs, double adop_cycles, GpsTime t);
  // Frames the current cold candidate has been repeated (0 = none waiting).
  int count() const { return count_; }

 private:
  ColdFixOptions options_;
  std::map<std::tuple<int, int, int>, int64_t> integers_;
  GpsTime t_;
  int count_ = 0;
};

}  // namespace canyon::tdla
