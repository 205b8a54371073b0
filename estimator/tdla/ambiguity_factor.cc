#include "estimator/tdla/ambiguity_factor.h"

#include <ceres/sized_cost_function.h>

namespace canyon::tdla {
namespace {

class AmbiguityFactor final : public ceres::SizedCostFunction<1, 1, 1> {
 public:
  explicit AmbiguityFactor(double sigma_cycles) : inv_sigma_(1.0 / sigma_cycles) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    r[0] = (p[0][0] - p[1][0]) * inv_sigma_;
    if (j != nullptr) {
      if (j[0] != nullptr) j[0][0] = inv_sigma_;
      if (j[1] != nullptr) j[1][0] = -inv_sigma_;
    }
    return true;
  }

 private:
  double inv_sigma_;
};

class AmbiguityHold final : public ceres::SizedCostFunction<1, 1> {
 public:
  AmbiguityHold(double fixed_cycles, double sigma_cycles)
      : fixed_(fixed_cycles), inv_sigma_(1.0 / sigma_cycles) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    r[0] = (p[0][0] - fixed_) * inv_sigma_;
    if (j != nullptr && j[0] != nullptr) j[0][0] = inv_sigma_;
    return true;
  }

 private:
  double fixed_, inv_sigma_;
};

class MasterChange final : public ceres::SizedCostFunction<1, 1, 1, 1> {
 public:
  explicit MasterChange(double sigma_cycles) : inv_sigma_(1.0 / sigma_cycles) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    r[0] = (p[0][0] - p[1][0] + p[2][0]) * inv_sigma_;
    if (j != nullptr) {
      if (j[0] != nullptr) j[0][0] = inv_sigma_;
      if (j[1] != nullptr) j[1][0] = -inv_sigma_;
      if (j[2] != nullptr) j[2][0] = inv_sigma_;
    }
    return true;
  }

 private:
  double inv_sigma_;
};

class MasterChangeOfOldMaster final : public ceres::SizedCostFunction<1, 1, 1> {
 public:
  explicit MasterChangeOfOldMaster(double sigma_cycles) : inv_sigma_(1.0 / sigma_cycles) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    r[0] = (p[0][0] + p[1][0]) * inv_sigma_;
    if (j != nullptr) {
      if (j[0] != nullptr) j[0][0] = inv_sigma_;
      if (j[1] != nullptr) j[1][0] = inv_sigma_;
    }
    return true;
  }

 private:
  double inv_sigma_;
};

}  // namespace

ceres::CostFunction* CreateMasterChangeFactor(double sigma_cycles, bool with_old_pair) {
  if (with_old_pair) return new MasterChange(sigma_cycles);
  return new MasterChangeOfOldMaster(sigma_cycles);
}

ceres::CostFunction* CreateAmbiguityFactor(double sigma_cycles) {
  return new AmbiguityFactor(sigma_cycles);
}

ceres::CostFunction* CreateAmbiguityHoldFactor(double fixed_cycles, double sigma_cycles) {
  return new AmbiguityHold(fixed_cycles, sigma_cycles);
}

}  // namespace canyon::tdla
