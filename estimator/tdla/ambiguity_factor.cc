#include "estimator/tdla/ambiguity_factor.h"

#include <ceres/sized_cost_function.h>

namespace canyon::tdla {
namespace {

// r = (sum_k S_k N_k) / sigma over one-dimensional blocks N_k, S_k = +-1: the constancy link
// (+N_t, -N_t-1) and the two master-change forms (ambiguity_factor.h).
template <int... S>
class SignedAmbiguitySum final : public ceres::SizedCostFunction<1, (S * 0 + 1)...> {
 public:
  explicit SignedAmbiguitySum(double sigma_cycles) : inv_sigma_(1.0 / sigma_cycles) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    constexpr int kSigns[] = {S...};
    r[0] = 0.0;
    for (int k = 0; k < static_cast<int>(sizeof...(S)); ++k) r[0] += kSigns[k] * p[k][0];
    r[0] *= inv_sigma_;
    if (j != nullptr) {
      for (int k = 0; k < static_cast<int>(sizeof...(S)); ++k) {
        if (j[k] != nullptr) j[k][0] = kSigns[k] * inv_sigma_;
      }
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

}  // namespace

ceres::CostFunction* CreateMasterChangeFactor(double sigma_cycles, bool with_old_pair) {
  if (with_old_pair) return new SignedAmbiguitySum<1, -1, 1>(sigma_cycles);
  return new SignedAmbiguitySum<1, 1>(sigma_cycles);
}

ceres::CostFunction* CreateAmbiguityFactor(double sigma_cycles) {
  return new SignedAmbiguitySum<1, -1>(sigma_cycles);
}

ceres::CostFunction* CreateAmbiguityHoldFactor(double fixed_cycles, double sigma_cycles) {
  return new AmbiguityHold(fixed_cycles, sigma_cycles);
}

}  // namespace canyon::tdla
