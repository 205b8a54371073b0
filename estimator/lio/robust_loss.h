// The robust loss of a factor family (LiDAR point-to-plane, DD code), chosen by name.
// Huber (linear beyond the scale) bounds an outlier's pull but never removes it: a bus that
// fills 40 % of a sweep, or a reflected code 5 sigma off at every epoch of a stretch, still drags
// the window by its count. Cauchy, rho(s) = c^2 log(1 + s / c^2), redescends: its influence
// falls as 1 / residual beyond the scale (Ceres' CauchyLoss; Triggs et al. 2000, "Bundle
// adjustment - a modern synthesis", Sec. 3.6). Measured in docs/lio.md and docs/tdla.md.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <ceres/loss_function.h>

namespace canyon::lio {

enum class RobustLoss { kHuber, kCauchy };

const char* RobustLossName(RobustLoss l);
std::optional<RobustLoss> RobustLossFromName(const std::string& name);
// The loss on a whitened residual with the given scale (> 0; in sigmas).
std::unique_ptr<ceres::LossFunction> MakeRobustLoss(RobustLoss l, double scale);

}  // namespace canyon::lio
