#include "estimator/tdla/dd_code_factor.h"

#include <ceres/autodiff_cost_function.h>

namespace canyon::tdla {
namespace {

struct DdCodeTwoPoses {
  explicit DdCodeTwoPoses(const DdCodeMeasurement& m) : m_(m) {}
  template <typename T>
  bool operator()(const T* pose_k, const T* pose_k1, T* r) const {
    const T* no_offset = nullptr;
    r[0] = (T(m_.dd_code_m) - DdRangeGeometry(m_, pose_k, pose_k1, no_offset)) / T(m_.sigma_m);
    return true;
  }
  DdCodeMeasurement m_;
};

struct DdCodeTwoPosesOffset {
  explicit DdCodeTwoPosesOffset(const DdCodeMeasurement& m) : m_(m) {}
  template <typename T>
  bool operator()(const T* pose_k, const T* pose_k1, const T* offset, T* r) const {
    r[0] = (T(m_.dd_code_m) - DdRangeGeometry(m_, pose_k, pose_k1, offset)) / T(m_.sigma_m);
    return true;
  }
  DdCodeMeasurement m_;
};

struct DdCodeOnePose {
  explicit DdCodeOnePose(const DdCodeMeasurement& m) : m_(m) {}
  template <typename T>
  bool operator()(const T* pose, T* r) const {
    const T* no_offset = nullptr;
    r[0] = (T(m_.dd_code_m) - DdRangeGeometry(m_, pose, pose, no_offset)) / T(m_.sigma_m);
    return true;
  }
  DdCodeMeasurement m_;
};

}  // namespace

ceres::CostFunction* CreateDdCodeFactor(const DdCodeMeasurement& m, bool single_pose) {
  if (single_pose) {
    return new ceres::AutoDiffCostFunction<DdCodeOnePose, 1, 7>(new DdCodeOnePose(m));
  }
  return new ceres::AutoDiffCostFunction<DdCodeTwoPoses, 1, 7, 7>(new DdCodeTwoPoses(m));
}

ceres::CostFunction* CreateDdCodeFactorWithOffset(const DdCodeMeasurement& m) {
  return new ceres::AutoDiffCostFunction<DdCodeTwoPosesOffset, 1, 7, 7, 3>(
      new DdCodeTwoPosesOffset(m));
}

double DdCodeResidual(const DdCodeMeasurement& m, const double* pose_k, const double* pose_k1,
                      const double* offset_enu_m) {
  return (m.dd_code_m - DdRangeGeometry(m, pose_k, pose_k1, offset_enu_m)) / m.sigma_m;
}

}  // namespace canyon::tdla
