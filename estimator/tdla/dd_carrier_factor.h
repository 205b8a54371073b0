// DD carrier-phase factor on the interpolated keyframe states with a DD ambiguity state (the
// paper's eqs. 6, 8, 10 with the bracketed geometry; phase in cycles, one wavelength):
//
//   r = ( lambda psi_DD - [(r_r^s - r_e^s) - (r_r^w - r_e^w)] - lambda N_DD ) / sigma_phase,
// N_DD in cycles (the paper writes N_DD in metres in eq. 10; its eq. 16 and the LAMBDA search
// need cycles). Ranges as dd_code_factor.h. Parameter blocks: pose_k[7], pose_k+1[7] (or one
// pose[7] with `single_pose`), N_DD[1]; with the map offset: pose_k, pose_k+1,
// offset_enu_m[3], N_DD. Ceres stays in dd_carrier_factor.cc.
#pragma once

#include "estimator/tdla/dd_code_factor.h"

namespace canyon::tdla {

struct DdCarrierMeasurement {
  EpochLink link;
  DdSatellite s, w;
  double dd_phase_cycles = 0.0;  // (psi_r^s - psi_e^s) - (psi_r^w - psi_e^w)
  double wavelength_m = 0.0;     // s and w on the same wavelength
  double sigma_m = 0.01;
};

ceres::CostFunction* CreateDdCarrierFactor(const DdCarrierMeasurement& m, bool single_pose = false);
ceres::CostFunction* CreateDdCarrierFactorWithOffset(const DdCarrierMeasurement& m);

// offset nullptr = zero.
double DdCarrierResidual(const DdCarrierMeasurement& m, const double* pose_k,
                         const double* pose_k1, double ambiguity_cycles,
                         const double* offset_enu_m = nullptr);

// The DD ambiguity (cycles, real) that zeroes the residual at the given states (eq. 16 in
// cycles: N_DD = psi_DD - geometry_DD / lambda).
double DdCarrierAmbiguityAt(const DdCarrierMeasurement& m, const double* pose_k,
                            const double* pose_k1, const double* offset_enu_m = nullptr);

}  // namespace canyon::tdla
