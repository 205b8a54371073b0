#include "estimator/tdla/dd_carrier_factor.h"

#include <ceres/autodiff_cost_function.h>

namespace canyon::tdla {
namespace {

template <typename T>
T Residual(const DdCarrierMeasurement& m, const T* pose_k, const T* pose_k1, const T* offset,
           const T* amb) {
  const T lambda(m.wavelength_m);
  return (lambda * T(m.dd_phase_cycles) - DdRangeGeometry(m, pose_k, pose_k1, offset) -
          lambda * amb[0]) / T(m.sigma_m);
}

struct DdCarrierTwoPoses {
  explicit DdCarrierTwoPoses(const DdCarrierMeasurement& m) : m_(m) {}
  template <typename T>
  bool operator()(const T* pose_k, const T* pose_k1, const T* amb, T* r) const {
    r[0] = Residual(m_, pose_k, pose_k1, static_cast<const T*>(nullptr), amb);
    return true;
  }
  DdCarrierMeasurement m_;
};

struct DdCarrierTwoPosesOffset {
  explicit DdCarrierTwoPosesOffset(const DdCarrierMeasurement& m) : m_(m) {}
  template <typename T>
  bool operator()(const T* pose_k, const T* pose_k1, const T* offset, const T* amb, T* r) const {
    r[0] = Residual(m_, pose_k, pose_k1, offset, amb);
    return true;
  }
  DdCarrierMeasurement m_;
};

struct DdCarrierOnePose {
  explicit DdCarrierOnePose(const DdCarrierMeasurement& m) : m_(m) {}
  template <typename T>
  bool operator()(const T* pose, const T* amb, T* r) const {
    r[0] = Residual(m_, pose, pose, static_cast<const T*>(nullptr), amb);
    return true;
  }
  DdCarrierMeasurement m_;
};

}  // namespace

ceres::CostFunction* CreateDdCarrierFactor(const DdCarrierMeasurement& m, bool single_pose) {
  if (single_pose) {
    return new ceres::AutoDiffCostFunction<DdCarrierOnePose, 1, 7, 1>(new DdCarrierOnePose(m));
  }
  return new ceres::AutoDiffCostFunction<DdCarrierTwoPoses, 1, 7, 7, 1>(new DdCarrierTwoPoses(m));
}

ceres::CostFunction* CreateDdCarrierFactorWithOffset(const DdCarrierMeasurement& m) {
  return new ceres::AutoDiffCostFunction<DdCarrierTwoPosesOffset, 1, 7, 7, 3, 1>(
      new DdCarrierTwoPosesOffset(m));
}

double DdCarrierResidual(const DdCarrierMeasurement& m, const double* pose_k,
                         const double* pose_k1, double ambiguity_cycles,
                         const double* offset_enu_m) {
  return Residual(m, pose_k, pose_k1, offset_enu_m, &ambiguity_cycles);
}

double DdCarrierAmbiguityAt(const DdCarrierMeasurement& m, const double* pose_k,
                            const double* pose_k1, const double* offset_enu_m) {
  return m.dd_phase_cycles - DdRangeGeometry(m, pose_k, pose_k1, offset_enu_m) / m.wavelength_m;
}

}  // namespace canyon::tdla
