#include "estimator/tdla/vs_balance.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/random.h"

namespace canyon::tdla {

double VsBalanceWeight(const VsBalanceInput& in) {
  if (in.num_virtual <= 0 || !(in.vs_weight > 0.0)) return 0.0;
  if (!(in.real_information > 0.0)) return 0.0;
  const double i_vs = in.num_virtual / (in.vs_sigma_m * in.vs_sigma_m);
  return in.vs_weight * in.real_information / i_vs;
}

std::vector<int> SelectVirtualSatellites(int num_candidates, int k, uint64_t seed) {
  std::vector<int> idx(std::max(0, num_candidates));
  std::iota(idx.begin(), idx.end(), 0);
  if (k >= num_candidates) return idx;
  if (k <= 0) return {};
  RandomStream rng(seed);
  for (int i = 0; i < k; ++i) {
    const int j = static_cast<int>(rng.UniformInt(i, num_candidates - 1));
    std::swap(idx[i], idx[j]);
  }
  idx.resize(k);
  std::sort(idx.begin(), idx.end());
  return idx;
}

}  // namespace canyon::tdla
