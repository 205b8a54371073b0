// The cold-fix gate (estimator/tdla/cold_fix_gate.h): warm fixes pass at once; a cold one needs
// the ADOP limit and the same integers over consecutive frames.
#include <gtest/gtest.h>

#include "estimator/tdla/cold_fix_gate.h"

namespace canyon::tdla {
namespace {

GpsTime Frame(int k) { return GpsTime::FromWeekTow(2158, 95600.0 + 0.1 * k); }

// Pairs (satellite i against master 0) with integers 10 + i, the first `held` on held chains.
std::vector<FixCandidatePair> Pairs(int n, int held, int change_index = -1) {
  std::vector<FixCandidatePair> p;
  for (int i = 1; i <= n; ++i) {
    p.push_back({{i, 0, 0}, 10 + i + (i == change_index ? 1 : 0), i <= held});
  }
  return p;
}

TEST(ColdFixGate, OffByDefaultAndWarmFixesPassAtOnce) {
  ColdFixGate off(ColdFixOptions{});
  EXPECT_TRUE(off.Accept(Pairs(5, 0), 0.45, Frame(0)));
  ColdFixGate gate(ColdFixOptions{4, 3, 0.4});
  // Four pairs on held chains: warm, whatever the ADOP.
  EXPECT_TRUE(gate.Accept(Pairs(6, 4), 0.9, Frame(0)));
  EXPECT_EQ(gate.count(), 0);
}

TEST(ColdFixGate, ColdFixNeedsTheAdopLimitAndRepeatedIntegers) {
  ColdFixGate gate(ColdFixOptions{4, 3, 0.4});
  // Above the ADOP limit: refused, and nothing waits.
  EXPECT_FALSE(gate.Accept(Pairs(6, 3), 0.41, Frame(0)));
  EXPECT_EQ(gate.count(), 0);
  // Within it: the third consecutive frame with the same integers is accepted.
  EXPECT_FALSE(gate.Accept(Pairs(6, 0), 0.30, Frame(1)));
  EXPECT_FALSE(gate.Accept(Pairs(6, 0), 0.30, Frame(2)));
  EXPECT_TRUE(gate.Accept(Pairs(6, 0), 0.30, Frame(3)));
  EXPECT_EQ(gate.count(), 3);
  // One integer changes: the count starts again.
  EXPECT_FALSE(gate.Accept(Pairs(6, 0, 2), 0.30, Frame(4)));
  EXPECT_EQ(gate.count(), 1);
  EXPECT_FALSE(gate.Accept(Pairs(6, 0, 2), 0.30, Frame(5)));
  // A frame skipped (no attempt at frame 6): not consecutive.
  EXPECT_FALSE(gate.Accept(Pairs(6, 0, 2), 0.30, Frame(7)));
  EXPECT_EQ(gate.count(), 1);
  // A pair more or less does not matter while at least 4 are shared and agree.
  EXPECT_FALSE(gate.Accept(Pairs(7, 0, 2), 0.30, Frame(8)));
  EXPECT_TRUE(gate.Accept(Pairs(5, 0, 2), 0.30, Frame(9)));
  // Only 3 shared pairs: no confirmation.
  EXPECT_FALSE(gate.Accept(Pairs(3, 0, 2), 0.30, Frame(10)));
  EXPECT_EQ(gate.count(), 1);
}

}  // namespace
}  // namespace canyon::tdla
