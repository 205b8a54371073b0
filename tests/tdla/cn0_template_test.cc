// The line-of-sight C/N0 template (estimator/tdla/cn0_template.h): the percentile of each 10 deg
// elevation bin, borrowed from the nearest filled bin, none before any bin is filled.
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

}  // namespace
}  // namespace canyon::tdla
