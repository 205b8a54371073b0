// The balancing weight of the virtual satellites (the paper's eq. 23, in its intended form).
//
// As printed, w = n_virtual / n_real: with 200 VS and 5 real DD satellites the VS block would
// be weighted 40 times up, which contradicts the stated purpose ("this enables real satellites
// to be effective even in small numbers"). Our reading (docs/tdla.md): scale the VS block so
// that its total information equals vs_weight times that of the real DD block of the epoch,
//
//   w = vs_weight * I_real / I_vs,   I_real = sum over the real DD code rows of 1 / sigma_i^2,
//   I_vs = n_virtual / sigma_L^2,
// i.e. each VS row gets information w / sigma_L^2 and the n_virtual rows together carry
// vs_weight * I_real. With the row count as the information measure (all sigmas equal) this
// is w = vs_weight * n_real / n_virtual, the printed ratio inverted. Only the code rows count
// (since session 8): a carrier row brings its own ambiguity and alone says nothing about the
// position; counted with its sigma (a hundredth of the code's) it made the 200 VS ten thousand
// times the code's weight, which on the world-frame NLOS map (VsMap::kNlos) would pin the
// position to the map and leave the GNSS without a say. vs_weight = 0 switches the
// VS off; `--vs-weight` sets it (Fig. 11: 0 .. 2.5). With no real rows (a GNSS outage) the
// VS are off too (w = 0): they balance real satellites, and without any they would only count
// the LIO's own LiDAR matches a second time. (Until session 6 they kept w = 1 then; in
// urban_canyon_2 that doubled LiDAR weight, carried by the marginalisation prior into the next
// GNSS epochs, was part of a window runaway: 15 m/s velocity error 20 s after an outage.)
#pragma once

#include <cstdint>
#include <vector>

namespace canyon::tdla {

struct VsBalanceInput {
  double real_information = 0.0;  // sum of 1 / sigma^2 over the real DD code rows (m^-2)
  int num_virtual = 0;
  double vs_sigma_m = 0.05;
  double vs_weight = 1.0;
};

double VsBalanceWeight(const VsBalanceInput& in);

// k of n candidate indices chosen at random without replacement (partial Fisher-Yates on a
// core/random.h stream seeded by `seed`), ascending. All n when k >= n.
std::vector<int> SelectVirtualSatellites(int num_candidates, int k, uint64_t seed);

}  // namespace canyon::tdla
