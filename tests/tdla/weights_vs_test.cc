// Weights (sigma_phase = sigma_code / 500, the paper 100; sigma_Doppler = 0.1 sigma_code, the
// paper sigma_code; sigma_N = sigma_phase), option validation, the VS balancing weight and the
// random selection.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "estimator/spp/code_weighting.h"
#include "estimator/tdla/gnss_weights.h"
#include "estimator/tdla/vs_balance.h"

namespace canyon::tdla {
namespace {

TEST(TdlaWeights, PaperRatios) {
  TdlaWeightOptions o;
  const ReceiverSignal rover{30.0 * 3.14159265358979 / 180.0, 35.0};
  const ReceiverSignal base{32.0 * 3.14159265358979 / 180.0, 45.0};
  const double var_s = SdCodeVarianceM2(o, rover, base);
  EXPECT_NEAR(var_s, CodeVarianceM2(o.code, rover.elevation_rad, 35.0) +
                         CodeVarianceM2(o.code, base.elevation_rad, 45.0), 1e-12);
  const double var_w = 0.7;
  const double lambda = 0.19;
  const DdSigmas s = DdFactorSigmas(o, var_s, var_w, lambda);
  EXPECT_NEAR(s.code_m, std::sqrt(var_s + var_w), 1e-12);
  EXPECT_NEAR(s.phase_m, s.code_m / 500.0, 1e-12);  // docs/tdla.md, Weights (the paper: 100)
  EXPECT_NEAR(s.ambiguity_cycles, s.phase_m / lambda, 1e-12);
  o.code_to_phase_ratio = 100.0;  // the paper's
  EXPECT_NEAR(DdFactorSigmas(o, var_s, var_w, lambda).phase_m, s.code_m / 100.0, 1e-12);
  o.code_to_phase_ratio = 500.0;
  // sigma_Doppler: 0.1 sigma_code by default (docs/tdla.md, "Doppler weight"), the paper's
  // sigma_code with the ratio 1.
  const double sigma_code = std::sqrt(CodeVarianceM2(o.code, rover.elevation_rad, 35.0));
  EXPECT_NEAR(DopplerSigmaMps(o, rover), 0.1 * sigma_code, 1e-12);
  o.doppler_to_code_ratio = 1.0;
  EXPECT_NEAR(DopplerSigmaMps(o, rover), sigma_code, 1e-12);
  // Lower C/N0 -> larger sigma.
  EXPECT_GT(SdCodeVarianceM2(o, {rover.elevation_rad, 25.0}, base), var_s);
}

TEST(TdlaOptions, Validation) {
  std::string why;
  EXPECT_TRUE(TdlaWeightOptions{}.IsValid(&why));
  EXPECT_TRUE(VsOptions{}.IsValid(&why));
  EXPECT_TRUE(NlosMapOptions{}.IsValid(&why));
  EXPECT_TRUE(TdSlipOptions{}.IsValid(&why));
  EXPECT_TRUE(PoseGraphOptions{}.IsValid(&why));
  TdlaWeightOptions w;
  w.code_to_phase_ratio = 0;
  EXPECT_FALSE(w.IsValid(&why));
  EXPECT_NE(why.find("code_to_phase_ratio"), std::string::npos);
  VsOptions v;
  v.vs_weight = -1;
  EXPECT_FALSE(v.IsValid(&why));
  v = {};
  v.plane_neighbours = 2;  // two points span no plane
  EXPECT_FALSE(v.IsValid(&why));
  EXPECT_NE(why.find("plane_neighbours"), std::string::npos);
  EXPECT_EQ(VsOptions{}.map, VsMap::kFixed);
  NlosMapOptions n;
  n.step_m = 0;
  EXPECT_FALSE(n.IsValid(&why));
  n = {};
  n.start_distance_m = 300;
  EXPECT_FALSE(n.IsValid(&why));
  TdSlipOptions t;
  t.min_satellites = 2;
  EXPECT_FALSE(t.IsValid(&why));
  EXPECT_EQ(NlosMapOptions{}.window_keyframes, 60);
  EXPECT_EQ(VsOptions{}.points_per_keyframe, 200);
}

TEST(VsBalance, TotalInformationEqualsWeightTimesReal) {
  // 6 DD code rows (sigma 1 m) and 6 carrier rows (sigma 1 cm) against 200 VS of sigma 5 cm.
  const double real = 6 * 1.0 + 6 * 1e4;
  VsBalanceInput in{real, 200, 0.05, 1.5};
  const double w = VsBalanceWeight(in);
  EXPECT_NEAR(w * 200 / (0.05 * 0.05), 1.5 * real, 1e-6 * real);
  // Equal sigmas: w = vs_weight * n_real / n_virtual (eq. 23 as printed, inverted).
  VsBalanceInput eq{10 / (0.05 * 0.05), 200, 0.05, 1.0};
  EXPECT_NEAR(VsBalanceWeight(eq), 10.0 / 200.0, 1e-12);
  // More real satellites -> more VS weight; vs_weight 0 switches them off; no real rows -> 0
  // (nothing to balance: they would only count the LIO's LiDAR matches twice).
  VsBalanceInput more = eq;
  more.real_information *= 2;
  EXPECT_GT(VsBalanceWeight(more), VsBalanceWeight(eq));
  eq.vs_weight = 0;
  EXPECT_EQ(VsBalanceWeight(eq), 0.0);
  VsBalanceInput outage{0.0, 200, 0.05, 1.0};
  EXPECT_EQ(VsBalanceWeight(outage), 0.0);
}

TEST(VsBalance, RandomSelectionDistinctDeterministic) {
  const std::vector<int> a = SelectVirtualSatellites(5000, 200, 7);
  ASSERT_EQ(a.size(), 200u);
  EXPECT_EQ(std::set<int>(a.begin(), a.end()).size(), 200u);
  EXPECT_GE(a.front(), 0);
  EXPECT_LT(a.back(), 5000);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_EQ(a, SelectVirtualSatellites(5000, 200, 7));
  EXPECT_NE(a, SelectVirtualSatellites(5000, 200, 8));
  // Spread over the candidates, not the first 200.
  EXPECT_GT(a.back(), 4000);
  EXPECT_EQ(SelectVirtualSatellites(50, 200, 7).size(), 50u);
  EXPECT_TRUE(SelectVirtualSatellites(50, 0, 7).empty());
}

}  // namespace
}  // namespace canyon::tdla
