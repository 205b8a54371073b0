// lio::RobustLoss: names round-trip, and the two losses against their closed forms
// (Huber: rho'(s) = 1 inside, c / sqrt(s) outside; Cauchy: rho'(s) = 1 / (1 + s / c^2)).
#include <cmath>

#include <gtest/gtest.h>

#include "estimator/lio/robust_loss.h"

namespace canyon::lio {
namespace {

TEST(RobustLoss, NamesRoundTripAndUnknownIsRejected) {
  for (RobustLoss l : {RobustLoss::kHuber, RobustLoss::kCauchy}) {
    EXPECT_EQ(RobustLossFromName(RobustLossName(l)), l);
  }
  EXPECT_FALSE(RobustLossFromName("Cauchy"));
  EXPECT_FALSE(RobustLossFromName(""));
}

TEST(RobustLoss, WeightsMatchTheClosedForms) {
  const double c = 1.5;
  const auto huber = MakeRobustLoss(RobustLoss::kHuber, c);
  const auto cauchy = MakeRobustLoss(RobustLoss::kCauchy, c);
  for (double r : {0.5, 1.0, 3.0, 10.0, 30.0}) {  // whitened residual
    const double s = r * r;
    double rho_h[3], rho_c[3];
    huber->Evaluate(s, rho_h);
    cauchy->Evaluate(s, rho_c);
    EXPECT_NEAR(rho_h[1], r <= c ? 1.0 : c / r, 1e-12) << r;
    EXPECT_NEAR(rho_c[0], c * c * std::log1p(s / (c * c)), 1e-12) << r;
    EXPECT_NEAR(rho_c[1], 1.0 / (1.0 + s / (c * c)), 1e-12) << r;
  }
  // The point of Cauchy: a 30-sigma outlier's influence rho'(s) r falls below a 3-sigma one's
  // (redescending); Huber's stays at its bound c.
  double a[3], b[3];
  cauchy->Evaluate(900.0, a);
  cauchy->Evaluate(9.0, b);
  EXPECT_LT(a[1] * 30.0, b[1] * 3.0);
  huber->Evaluate(900.0, a);
  huber->Evaluate(9.0, b);
  EXPECT_NEAR(a[1] * 30.0, c, 1e-12);
  EXPECT_NEAR(b[1] * 3.0, c, 1e-12);
}

}  // namespace
}  // namespace canyon::lio
