// The cold-fix gate (estimator/tdla/cold_fix_gate.h): warm fixes pass at once; a cold one needs
// the ADOP limit, the same integers over consecutive frames and, optionally, enough pairs.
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
  EXPECT_TRUE(off.Accept(Pairs(5, 0), 0.45, Frame(0), 5));
  ColdFixGate gate(ColdFixOptions{4, 3, 0.4});
  // Four pairs on held chains: warm, whatever the ADOP.
  EXPECT_TRUE(gate.Accept(Pairs(6, 4), 0.9, Frame(0), 6));
  EXPECT_EQ(gate.count(), 0);
}

TEST(ColdFixGate, ColdFixNeedsTheAdopLimitAndRepeatedIntegers) {
  ColdFixGate gate(ColdFixOptions{4, 3, 0.4});
  // Above the ADOP limit: refused, and nothing waits.
  EXPECT_FALSE(gate.Accept(Pairs(6, 3), 0.41, Frame(0), 6));
  EXPECT_EQ(gate.count(), 0);
  // Within it: the third consecutive frame with the same integers is accepted.
  EXPECT_FALSE(gate.Accept(Pairs(6, 0), 0.30, Frame(1), 6));
  EXPECT_FALSE(gate.Accept(Pairs(6, 0), 0.30, Frame(2), 6));
  EXPECT_TRUE(gate.Accept(Pairs(6, 0), 0.30, Frame(3), 6));
  EXPECT_EQ(gate.count(), 3);
  // One integer changes: the count starts again.
  EXPECT_FALSE(gate.Accept(Pairs(6, 0, 2), 0.30, Frame(4), 6));
  EXPECT_EQ(gate.count(), 1);
  EXPECT_FALSE(gate.Accept(Pairs(6, 0, 2), 0.30, Frame(5), 6));
  // A frame skipped (no attempt at frame 6): not consecutive.
  EXPECT_FALSE(gate.Accept(Pairs(6, 0, 2), 0.30, Frame(7), 6));
  EXPECT_EQ(gate.count(), 1);
  // A pair more or less does not matter while at least 4 are shared and agree.
  EXPECT_FALSE(gate.Accept(Pairs(7, 0, 2), 0.30, Frame(8), 7));
  EXPECT_TRUE(gate.Accept(Pairs(5, 0, 2), 0.30, Frame(9), 5));
  // Only 3 shared pairs: no confirmation.
  EXPECT_FALSE(gate.Accept(Pairs(3, 0, 2), 0.30, Frame(10), 3));
  EXPECT_EQ(gate.count(), 1);
}

TEST(ColdFixGate, ColdFixNeedsTheMinimumNumberOfPairsWarmFixesDoNot) {
  ColdFixGate gate(ColdFixOptions{4, 1, 0.4, 0.15, 8});
  // Cold in an epoch of 7 pairs: refused at any ADOP; of 8: accepted at once (no confirmation).
  EXPECT_FALSE(gate.Accept(Pairs(7, 0), 0.10, Frame(0), 7));
  EXPECT_EQ(gate.count(), 0);
  EXPECT_TRUE(gate.Accept(Pairs(8, 0), 0.39, Frame(1), 8));
  // Still cold (3 held) on 7: refused; warm (4 held) on 5: accepted.
  EXPECT_FALSE(gate.Accept(Pairs(7, 3), 0.10, Frame(2), 7));
  EXPECT_TRUE(gate.Accept(Pairs(5, 4), 0.45, Frame(3), 5));
  // The count is of the epoch's pairs: 5 fixable of 8 pass, 7 fixable of 7 do not.
  EXPECT_TRUE(gate.Accept(Pairs(5, 0), 0.30, Frame(4), 8));
  EXPECT_FALSE(gate.Accept(Pairs(7, 0), 0.30, Frame(5), 7));
  // The limit also holds with confirmation: 7 pairs never start the count.
  ColdFixGate confirm(ColdFixOptions{4, 2, 0.4, 0.15, 8});
  EXPECT_FALSE(confirm.Accept(Pairs(7, 0), 0.10, Frame(0), 7));
  EXPECT_FALSE(confirm.Accept(Pairs(7, 0), 0.10, Frame(1), 7));
  EXPECT_EQ(confirm.count(), 0);
  EXPECT_FALSE(confirm.Accept(Pairs(8, 0), 0.10, Frame(2), 8));
  EXPECT_TRUE(confirm.Accept(Pairs(8, 0), 0.10, Frame(3), 8));
}

TEST(ColdFixGate, FewPairsPassShortlyAfterAFix) {
  ColdFixGate gate(ColdFixOptions{4, 1, 0.4, 0.15, 8, 5.0});
  EXPECT_FALSE(gate.Accept(Pairs(5, 0), 0.20, Frame(0), 5));  // no fix yet
  gate.NoteFix(Frame(10));
  // 1.3 s and 4.9 s after the fix: 5 cold pairs pass (the ADOP limit still holds)...
  EXPECT_TRUE(gate.Accept(Pairs(5, 0), 0.20, Frame(23), 5));
  EXPECT_FALSE(gate.Accept(Pairs(5, 0), 0.41, Frame(24), 5));
  EXPECT_TRUE(gate.Accept(Pairs(5, 0), 0.20, Frame(59), 5));
  // ...5.1 s after: refused again.
  EXPECT_FALSE(gate.Accept(Pairs(5, 0), 0.20, Frame(61), 5));
  EXPECT_TRUE(gate.Accept(Pairs(8, 0), 0.20, Frame(62), 8));
}

}  // namespace
}  // namespace canyon::tdla
