#include "estimator/lio/robust_loss.h"

namespace canyon::lio {

const char* RobustLossName(RobustLoss l) {
  switch (l) {
    case RobustLoss::kHuber:
      return "huber";
    case RobustLoss::kCauchy:
      return "cauchy";
  }
  return "?";
}

std::optional<RobustLoss> RobustLossFromName(const std::string& name) {
  for (RobustLoss l : {RobustLoss::kHuber, RobustLoss::kCauchy}) {
    if (name == RobustLossName(l)) return l;
  }
  return std::nullopt;
}

std::unique_ptr<ceres::LossFunction> MakeRobustLoss(RobustLoss l, double scale) {
  if (l == RobustLoss::kCauchy) return std::make_unique<ceres::CauchyLoss>(scale);
  return std::make_unique<ceres::HuberLoss>(scale);
}

}  // namespace canyon::lio
