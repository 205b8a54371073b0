// Constant integer ambiguity factor between two epochs (the paper's eq. 15):
//   r = (N_DD,t - N_DD,t-1) / sigma_N,   N in cycles, sigma_N = sigma_phase / lambda.
// Analytic Jacobians (+1/sigma, -1/sigma). Blocks: N_t[1], N_t-1[1].
// The hold prior of a validated fix (fix and hold, tdla_window.h): r = (N - n_fixed) / sigma,
// one block N[1].
// A master change (our addition): the new pair's DD ambiguity from the old master's chains,
//   r = (N_s,w' - N_s,w + N_w',w) / sigma   (the old master's own ambiguity cancels),
// blocks N_s,w'[1], N_s,w[1], N_w',w[1]; when s is the old master w, N_s,w = 0 and the middle
// block is left out (CreateMasterChangeFactor(sigma, false)).
#pragma once

namespace ceres {
class CostFunction;
}

namespace canyon::tdla {

ceres::CostFunction* CreateAmbiguityFactor(double sigma_cycles);
ceres::CostFunction* CreateAmbiguityHoldFactor(double fixed_cycles, double sigma_cycles);
ceres::CostFunction* CreateMasterChangeFactor(double sigma_cycles, bool with_old_pair);

}  // namespace canyon::tdla
