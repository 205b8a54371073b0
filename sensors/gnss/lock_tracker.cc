#include "sensors/gnss/lock_tracker.h"

#include <algorithm>
#include <cmath>

namespace canyon::sensors {
namespace {
// The trackable times are sums of epoch intervals (ten 0.1 s steps sum to 0.9999999999999999).
constexpr double kTimeSlackS = 1e-9;
}  // namespace

LockTracker::LockTracker(const LockParams& p, uint64_t seed, const char* stream_name)
    : p_(p), rng_(seed, stream_name) {}

LockUpdate LockTracker::Update(const SatId& sat, const Signal& sig, double dt, bool receivable,
                               double cn0) {
  LockState& s = states_[{sat, sig}];
  LockUpdate u;
  // Code loop: hysteresis between its acquisition and tracking thresholds.
  if (s.code_locked && !(receivable && cn0 >= p_.code_tracking_cn0_dbhz)) {
    s.code_locked = false;
    s.code_trackable_for_s = 0;
  }
  if (!s.code_locked) {
    const bool acquirable = receivable && cn0 >= p_.code_acquisition_cn0_dbhz;
    s.code_trackable_for_s = acquirable ? s.code_trackable_for_s + dt : 0.0;
    if (s.code_trackable_for_s >= p_.reacquisition_s - kTimeSlackS || (dt == 0 && acquirable)) {
      s.code_locked = true;
    }
  }
  u.code_tracked = s.code_locked;
  // Carrier loop: only while the code is tracked.
  const bool trackable = s.code_locked && receivable && cn0 >= p_.tracking_cn0_dbhz;
  if (s.locked && !trackable) {
    s.locked = false;
    s.trackable_for_s = 0;
  }
  if (!s.locked) {
    if (s.code_locked && receivable && cn0 >= p_.acquisition_cn0_dbhz) {
      s.trackable_for_s += dt;
    } else {
      s.trackable_for_s = 0;
    }
    if (s.trackable_for_s >= p_.reacquisition_s - kTimeSlackS ||
        (dt == 0 && s.code_locked && receivable && cn0 >= p_.acquisition_cn0_dbhz)) {
      s.locked = true;
      s.locked_for_s = 0;
      s.ambiguity_cycles = rng_.UniformInt(-p_.ambiguity_range, p_.ambiguity_range);
      u.new_lock = true;
    }
  } else {
    s.locked_for_s += dt;
    // Slip rate: log-linear between the open-sky rate at 40 dB-Hz and the threshold rate.
    const double span = std::max(40.0 - p_.tracking_cn0_dbhz, 1.0);
    const double w = std::clamp((40.0 - cn0) / span, 0.0, 1.0);
    const double rate_per_min = p_.slip_rate_per_min_at_40dbhz * (1.0 - w) +
                                p_.slip_rate_per_min_at_threshold * w +
                                extra_slip_rate_per_min_;
    const double p_slip = 1.0 - std::exp(-rate_per_min / 60.0 * dt);
    if (rng_.Uniform() < p_slip) {
      int64_t jump = rng_.UniformInt(1, 5);
      if (rng_.Bernoulli(0.5)) jump = -jump;
      s.ambiguity_cycles += jump;
      u.slip = true;
      u.slip_flagged = rng_.Bernoulli(p_.slip_flag_probability);
    }
  }
  u.tracked = s.locked;
  u.ambiguity_cycles = s.ambiguity_cycles;
  return u;
}

}  // namespace canyon::sensors
