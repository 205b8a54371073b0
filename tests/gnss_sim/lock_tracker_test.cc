// Code and carrier loops of the lock tracker: each with its own acquisition / tracking
// hysteresis (docs/physics.md "Receiver"), the carrier only while the code is tracked.
#include "sensors/gnss/lock_tracker.h"

#include <gtest/gtest.h>

namespace canyon::sensors {
namespace {

const SatId kSat{GnssSystem::kGps, 5};

class LockTrackerLoops : public ::testing::Test {
 protected:
  LockParams Params() const {
    LockParams p;  // the defaults: carrier 28 / 22 dB-Hz, code 15 / 12 dB-Hz, 1 s to lock
    p.slip_rate_per_min_at_40dbhz = 0.0;
    p.slip_rate_per_min_at_threshold = 0.0;
    return p;
  }
  // Steps of 0.1 s at a constant C/N0; returns the last update.
  LockUpdate Hold(LockTracker* t, double cn0, int steps) {
    LockUpdate u;
    for (int i = 0; i < steps; ++i) u = t->Update(kSat, kGpsL1CA, 0.1, true, cn0);
    return u;
  }
};

TEST_F(LockTrackerLoops, DefaultsAreTheDataSheetAndPllValues) {
  const LockParams p;
  EXPECT_DOUBLE_EQ(p.code_tracking_cn0_dbhz, -160.0 + 174.0 - 2.0);
  EXPECT_DOUBLE_EQ(p.code_acquisition_cn0_dbhz, -157.0 + 174.0 - 2.0);
  EXPECT_DOUBLE_EQ(p.tracking_cn0_dbhz, 22.0);
  EXPECT_DOUBLE_EQ(p.acquisition_cn0_dbhz, 28.0);
}

TEST_F(LockTrackerLoops, WeakSignalIsCodeOnlyUntilStrongForOneSecond) {
  LockTracker t(Params(), 7);
  LockUpdate u = t.Update(kSat, kGpsL1CA, 0.0, true, 20.0);  // first epoch, 20 dB-Hz
  EXPECT_TRUE(u.code_tracked);
  EXPECT_FALSE(u.tracked);
  u = Hold(&t, 30.0, 9);  // 0.9 s above the carrier acquisition threshold: not yet
  EXPECT_TRUE(u.code_tracked);
  EXPECT_FALSE(u.tracked);
  u = Hold(&t, 30.0, 1);  // 1.0 s: the PLL locks with a new integer and the LLI bit
  EXPECT_TRUE(u.tracked);
  EXPECT_TRUE(u.new_lock);
  const int64_t n1 = u.ambiguity_cycles;
  u = Hold(&t, 22.5, 20);  // between the carrier thresholds: the lock holds
  EXPECT_TRUE(u.tracked);
  EXPECT_FALSE(u.new_lock);
  EXPECT_EQ(u.ambiguity_cycles, n1);
  u = Hold(&t, 21.5, 1);  // below 22 dB-Hz: carrier lost, code kept
  EXPECT_FALSE(u.tracked);
  EXPECT_TRUE(u.code_tracked);
  u = Hold(&t, 12.5, 30);  // between the code thresholds: code holds
  EXPECT_TRUE(u.code_tracked);
  u = Hold(&t, 11.5, 1);  // below 12 dB-Hz: nothing tracked
  EXPECT_FALSE(u.code_tracked);
  EXPECT_FALSE(u.tracked);
  u = Hold(&t, 14.5, 50);  // above tracking but below code acquisition: stays lost
  EXPECT_FALSE(u.code_tracked);
  u = Hold(&t, 30.0, 9);  // code reacquires after 1 s ...
  EXPECT_FALSE(u.code_tracked);
  u = Hold(&t, 30.0, 1);
  EXPECT_TRUE(u.code_tracked);
  EXPECT_FALSE(u.tracked);  // ... and the carrier needs a second with the code locked
  u = Hold(&t, 30.0, 8);
  EXPECT_FALSE(u.tracked);
  u = Hold(&t, 30.0, 1);
  EXPECT_TRUE(u.tracked);
  EXPECT_TRUE(u.new_lock);
  EXPECT_NE(u.ambiguity_cycles, n1);  // a new integer (equal with probability 1 / 2000001)
}

TEST_F(LockTrackerLoops, BlockedSignalLosesBothLoops) {
  LockTracker t(Params(), 8);
  LockUpdate u = t.Update(kSat, kGpsL1CA, 0.0, true, 45.0);
  EXPECT_TRUE(u.code_tracked);
  EXPECT_TRUE(u.tracked);
  u = t.Update(kSat, kGpsL1CA, 0.1, false, 45.0);
  EXPECT_FALSE(u.code_tracked);
  EXPECT_FALSE(u.tracked);
}

}  // namespace
}  // namespace canyon::sensors
