// The line-of-sight C/N0 template (estimator/tdla/cn0_template.h): the percentile of each 10 deg
// elevation bin, borrowed from the nearest filled bin, none before any bin is filled.
#include <cmath>

#include <gtest/gtest.h>

#include "estimator/tdla/cn0_template.h"

namespace canyon::tdla {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(Cn0Template, PercentileOfTheBinAndNearestFilledBin) {
  Cn0Template t(75.0, 20);
  EXPECT_FALSE(t.At(45 * kDeg).has_value());
  // 40 signals at 45-50 deg: C/N0 30.0, 30.5, ..., 49.5 dB-Hz; the 75th percentile is the 30th
  // value, 44.5 (reported at the centre of its 0.25 dB cell).
  for (int i = 0; i < 40; ++i) t.Add((45 + 0.1 * i) * kDeg, 30.0 + 0.5 * i);
  ASSERT_TRUE(t.At(47 * kDeg).has_value());
  EXPECT_NEAR(*t.At(47 * kDeg), 44.5, 0.25);
  // Other bins borrow it while they have fewer than 20 samples.
  for (int i = 0; i < 19; ++i) t.Add(15 * kDeg, 20.0);
  EXPECT_NEAR(*t.At(15 * kDeg), 44.5, 0.25);
  t.Add(15 * kDeg, 20.0);  // the 20th: the bin is its own now
  EXPECT_NEAR(*t.At(15 * kDeg), 20.0, 0.25);
  // 25 deg is one bin from 15 and two from 45: the nearer one is taken.
  EXPECT_NEAR(*t.At(25 * kDeg), 20.0, 0.25);
  // Non-finite input is ignored.
  t.Add(std::nan(""), 10.0);
  t.Add(60 * kDeg, std::nan(""));
  EXPECT_NEAR(*t.At(65 * kDeg), 44.5, 0.25);
  EXPECT_FALSE(t.At(std::nan("")).has_value());
}

TEST(Cn0Template, BelowNeedsATemplateAReportedCn0AndTheMargin) {
  Cn0Template t(75.0, 20);
  EXPECT_FALSE(t.Below(47 * kDeg, 10.0, 5.0));  // no template yet
  for (int i = 0; i < 40; ++i) t.Add((45 + 0.1 * i) * kDeg, 30.0 + 0.5 * i);
  const double level = *t.At(47 * kDeg);
  EXPECT_TRUE(t.Below(47 * kDeg, level - 5.5, 5.0));
  EXPECT_FALSE(t.Below(47 * kDeg, level - 5.0, 5.0));  // at the margin: not below it
  EXPECT_FALSE(t.Below(47 * kDeg, level - 4.5, 5.0));
  EXPECT_FALSE(t.Below(47 * kDeg, std::nan(""), 5.0));  // not reported: no evidence
}

TEST(Cn0Template, NonDecreasingWithElevation) {
  // 30-40 deg holds 40 line-of-sight signals at 38 dB-Hz; 40-50 deg holds 10 at 38 and 30 at
  // 29 (an NLOS signal the map finds clear): its own 75th percentile is 29.
  Cn0Template plain(75.0, 20), mono(75.0, 20, true);
  for (Cn0Template* t : {&plain, &mono}) {
    for (int i = 0; i < 40; ++i) t->Add(35 * kDeg, 38.0);
    for (int i = 0; i < 10; ++i) t->Add(45 * kDeg, 38.0);
    for (int i = 0; i < 30; ++i) t->Add(45 * kDeg, 29.0);
  }
  EXPECT_NEAR(*plain.At(45 * kDeg), 29.0, 0.25);
  EXPECT_NEAR(*mono.At(45 * kDeg), 38.0, 0.25);  // at least the 30-40 deg bin
  EXPECT_NEAR(*mono.At(35 * kDeg), 38.0, 0.25);
  // Lower bins are not raised by higher ones.
  for (int i = 0; i < 20; ++i) mono.Add(15 * kDeg, 25.0);
  EXPECT_NEAR(*mono.At(15 * kDeg), 25.0, 0.25);
}

}  // namespace
}  // namespace canyon::tdla
