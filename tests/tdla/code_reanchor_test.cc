// CodeOffsetCorrection (code_reanchor.h) on DD codes made exact for a true antenna: a window 49 m
// off (3 of 7 DD codes beyond the 30 m gate) gets the shift back to the centimetre, also with one
// NLOS code 150 m long among them; a window 4 m off (inside the gate), a third of the codes
// NLOS or too few pairs: none.
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "estimator/tdla/code_reanchor.h"
#include "tests/tdla/tdla_test_util.h"

namespace canyon::tdla {
namespace {

// DD codes of satellites at (az, el) with the first one as master, exact for an antenna at the
// pose shifted by `truth_offset_enu_m`.
std::vector<DdCodeMeasurement> ExactCodes(const std::array<double, 7>& pose,
                                          const Eigen::Vector3d& truth_offset_enu_m, int n) {
  const double az_el[][2] = {{10, 75}, {80, 50}, {150, 35}, {220, 60}, {300, 40},
                             {40, 25}, {260, 20}, {190, 70}, {120, 55}, {340, 30}};
  const Eigen::Vector3d base = test::BaseEcef();
  std::vector<DdCodeMeasurement> out;
  for (int i = 1; i < n; ++i) {
    DdCodeMeasurement m;
    m.link = test::TestLink(0.0, Eigen::Vector3d(0.0, 0.86, -0.31));
    m.w.sat_ecef_m = test::SatelliteEcef(az_el[0][0], az_el[0][1]);
    m.s.sat_ecef_m = test::SatelliteEcef(az_el[i][0], az_el[i][1]);
    m.w.base_range_m = (m.w.sat_ecef_m - base).norm();
    m.s.base_range_m = (m.s.sat_ecef_m - base).norm();
    m.sigma_m = 3.0;
    m.dd_code_m = DdRangeGeometry(m, pose.data(), pose.data(), truth_offset_enu_m.data());
    out.push_back(m);
  }
  return out;
}

TEST(CodeReanchor, FindsTheShiftOfAWindowThatLostTrack) {
  const std::array<double, 7> pose = test::Pose(Eigen::Vector3d(120.0, -40.0, 1.8), 0.7);
  const Eigen::Vector3d truth(40.0, -25.0, 8.0), window(-1.0, 2.0, 0.5);
  std::vector<DdCodeMeasurement> codes = ExactCodes(pose, truth, 8);
  const CodeReanchorOptions o;
  std::optional<Eigen::Vector3d> d = CodeOffsetCorrection(codes, pose.data(), pose.data(), window.data(), o);
  ASSERT_TRUE(d);
  EXPECT_LT((window + *d - truth).norm(), 0.01) << d->transpose();
  // One reflected code 150 m long: the Cauchy reweighting leaves it out.
  codes[3].dd_code_m += 150.0;
  d = CodeOffsetCorrection(codes, pose.data(), pose.data(), window.data(), o);
  ASSERT_TRUE(d);
  EXPECT_LT((window + *d - truth).norm(), 0.05) << d->transpose();
}

TEST(CodeReanchor, LeavesAWindowInsideTheGateAndFewPairsAlone) {
  const std::array<double, 7> pose = test::Pose(Eigen::Vector3d(0.0, 0.0, 1.8), 0.0);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const CodeReanchorOptions o;
  EXPECT_FALSE(CodeOffsetCorrection(ExactCodes(pose, Eigen::Vector3d(3.0, -2.0, 1.0), 8),
                                    pose.data(), pose.data(), zero.data(), o));
  // A window on the truth with three NLOS codes 60 m long among 9 (a third beyond the gate):
  // the robust shift is small, below min_shift_m.
  std::vector<DdCodeMeasurement> nlos = ExactCodes(pose, zero, 10);
  nlos[1].dd_code_m += 60.0;
  nlos[4].dd_code_m += 60.0;
  nlos[6].dd_code_m += 60.0;
  EXPECT_FALSE(CodeOffsetCorrection(nlos, pose.data(), pose.data(), zero.data(), o));
  // 6 pairs 49 m off: below min_pairs (7), a few reflected codes could be the majority.
  EXPECT_FALSE(CodeOffsetCorrection(ExactCodes(pose, Eigen::Vector3d(40.0, -25.0, 8.0), 7),
                                    pose.data(), pose.data(), zero.data(), o));
  EXPECT_TRUE(CodeOffsetCorrection(ExactCodes(pose, Eigen::Vector3d(40.0, -25.0, 8.0), 8),
                                   pose.data(), pose.data(), zero.data(), o));
}

}  // namespace
}  // namespace canyon::tdla
