#include "estimator/tdla/cold_fix_gate.h"

namespace canyon::tdla {

bool ColdFixGate::Accept(const std::vector<FixCandidatePair>& pairs, double adop_cycles,
                         GpsTime t, int epoch_pairs) {
  int held = 0;
  for (const FixCandidatePair& p : pairs) held += p.on_held_chain ? 1 : 0;
  if (held >= options_.min_pairs) {  // warm: the hold carries the integers
    count_ = 0;
    return true;
  }
  const bool recent = has_fix_ && t - last_fix_ <= options_.recent_fix_s;
  if ((!recent && epoch_pairs < options_.min_cold_ambiguities) ||
      !(adop_cycles <= options_.max_adop_cycles)) {
    count_ = 0;
    return false;
  }
  std::map<std::tuple<int, int, int>, int64_t> now;
  for (const FixCandidatePair& p : pairs) now[p.key] = p.integer;
  int common = 0;
  bool agree = true;
  for (const auto& [key, n] : now) {
    auto it = integers_.find(key);
    if (it == integers_.end()) continue;
    ++common;
    agree = agree && it->second == n;
  }
  const bool continues = count_ > 0 && t - t_ <= options_.max_frame_gap_s && agree &&
                         common >= options_.min_pairs;
  count_ = continues ? count_ + 1 : 1;
  integers_ = std::move(now);
  t_ = t;
  return count_ >= options_.confirm_frames;
}

}  // namespace canyon::tdla
