#include "estimator/tdla/pose_graph.h"

#include <algorithm>
#include <array>

#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/product_manifold.h>
#include <ceres/solver.h>

namespace canyon::tdla {
namespace {

struct RelativePoseCost {
  RelativePoseCost(const MapPose& a, const MapPose& b, double sigma_t, double sigma_r)
      : t_rel_(a.q_enu_body.conjugate() * (b.p_enu_m - a.p_enu_m)),
        q_rel_(a.q_enu_body.conjugate() * b.q_enu_body),
        inv_t_(1.0 / sigma_t),
        inv_r_(1.0 / sigma_r) {}
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> pa(a), pb(b);
    Eigen::Map<const Eigen::Quaternion<T>> qa(a + 3), qb(b + 3);
    const Eigen::Matrix<T, 3, 1> t = qa.conjugate() * (pb - pa) - t_rel_.cast<T>();
    const Eigen::Quaternion<T> dq = q_rel_.cast<T>().conjugate() * (qa.conjugate() * qb);
    const T sign = dq.w() < T(0) ? T(-1) : T(1);
    for (int i = 0; i < 3; ++i) {
      r[i] = t[i] * T(inv_t_);
      r[3 + i] = T(2.0) * sign * dq.vec()[i] * T(inv_r_);
    }
    return true;
  }
  Eigen::Vector3d t_rel_;
  Eigen::Quaterniond q_rel_;
  double inv_t_, inv_r_;
};

struct AntennaPriorCost {
  AntennaPriorCost(const Eigen::Vector3d& p, const Eigen::Vector3d& sigma, const Eigen::Vector3d& l)
      : p_(p), inv_sigma_(sigma.cwiseInverse()), l_(l) {}
  template <typename T>
  bool operator()(const T* pose, T* r) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p(pose);
    Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    const Eigen::Matrix<T, 3, 1> d = p + q * l_.cast<T>() - p_.cast<T>();
    for (int i = 0; i < 3; ++i) r[i] = d[i] * T(inv_sigma_[i]);
    return true;
  }
  Eigen::Vector3d p_, inv_sigma_, l_;
};

// Weak absolute rotation prior toward the LIO's own attitude: r = 2 vec(q_lio^-1 q) / sigma.
// Position priors alone leave the graph's rotation free about them when they cluster (a slow
// start, one fixed epoch after an outage); nodes extrapolated from a rotated graph then run
// away linearly.
struct RotationPriorCost {
  RotationPriorCost(const Eigen::Quaterniond& q, double sigma) : q_(q), inv_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* pose, T* r) const {
    Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    const Eigen::Quaternion<T> dq = q_.cast<T>().conjugate() * q;
    const T sign = dq.w() < T(0) ? T(-1) : T(1);
    for (int i = 0; i < 3; ++i) r[i] = T(2.0) * sign * dq.vec()[i] * T(inv_);
    return true;
  }
  Eigen::Quaterniond q_;
  double inv_;
};

MapPose Compose(const MapPose& a, const MapPose& b) {  // a * b
  return {a.p_enu_m + a.q_enu_body * b.p_enu_m, (a.q_enu_body * b.q_enu_body).normalized()};
}
MapPose Inverse(const MapPose& a) {
  const Eigen::Quaterniond qi = a.q_enu_body.conjugate();
  return {-(qi * a.p_enu_m), qi};
}

}  // namespace

void GlobalPoseGraph::AddKeyframe(int64_t id, const MapPose& lio_pose) {
  MapPose start = lio_pose;
  if (!lio_.empty()) {
    const auto& [prev_id, prev_lio] = *lio_.rbegin();
    const MapPose correction = Compose(poses_.at(prev_id), Inverse(prev_lio));
    start = Compose(correction, lio_pose);
  }
  lio_[id] = lio_pose;
  poses_[id] = start;
}

bool GlobalPoseGraph::AddGnssPrior(int64_t id, const Eigen::Vector3d& p_antenna_enu_m,
                                   const Eigen::Vector3d& sigma_enu_m) {
  if (!lio_.count(id) || !p_antenna_enu_m.allFinite() || !(sigma_enu_m.minCoeff() > 0)) {
    return false;
  }
  priors_.push_back({id, p_antenna_enu_m, sigma_enu_m});
  return true;
}

Status GlobalPoseGraph::Optimize() {
  if (poses_.empty()) return Status::Ok();
  std::vector<int64_t> ids;
  for (const auto& [id, p] : poses_) ids.push_back(id);
  const size_t first_free =
      options_.max_free_nodes > 0 && ids.size() > static_cast<size_t>(options_.max_free_nodes)
          ? ids.size() - options_.max_free_nodes
          : 0;
  const size_t first_used = first_free > 0 ? first_free - 1 : 0;  // one fixed anchor before
  std::map<int64_t, std::array<double, 7>> x;
  for (size_t i = first_used; i < ids.size(); ++i) {
    const MapPose& p = poses_.at(ids[i]);
    x[ids[i]] = {p.p_enu_m.x(), p.p_enu_m.y(), p.p_enu_m.z(), p.q_enu_body.x(),
                 p.q_enu_body.y(), p.q_enu_body.z(), p.q_enu_body.w()};
  }
  ceres::Problem problem;
  for (auto& [id, v] : x) {
    problem.AddParameterBlock(v.data(), 7,
                              new ceres::ProductManifold<ceres::EuclideanManifold<3>,
                                                         ceres::EigenQuaternionManifold>());
  }
  for (size_t i = first_used + 1; i < ids.size(); ++i) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseCost, 6, 7, 7>(new RelativePoseCost(
        lio_.at(ids[i - 1]), lio_.at(ids[i]), options_.rel_translation_sigma_m,
        options_.rel_rotation_sigma_rad));
    problem.AddResidualBlock(cost, nullptr, x[ids[i - 1]].data(), x[ids[i]].data());
  }
  if (options_.abs_rotation_sigma_rad > 0) {
    for (size_t i = first_free; i < ids.size(); ++i) {
      auto* cost = new ceres::AutoDiffCostFunction<RotationPriorCost, 3, 7>(
          new RotationPriorCost(lio_.at(ids[i]).q_enu_body, options_.abs_rotation_sigma_rad));
      problem.AddResidualBlock(cost, nullptr, x[ids[i]].data());
    }
  }
  int used_priors = 0;
  for (const Prior& pr : priors_) {
    auto it = x.find(pr.id);
    if (it == x.end() || pr.id < ids[first_free]) continue;
    auto* cost = new ceres::AutoDiffCostFunction<AntennaPriorCost, 3, 7>(
        new AntennaPriorCost(pr.p_enu_m, pr.sigma_m, lever_arm_body_m_));
    problem.AddResidualBlock(cost, nullptr, it->second.data());
    ++used_priors;
  }
  if (first_free > 0) {
    problem.SetParameterBlockConstant(x[ids[first_used]].data());
  } else if (used_priors == 0) {
    problem.SetParameterBlockConstant(x[ids[0]].data());
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = options_.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable()) return Failure("global pose graph: " + summary.message);
  for (auto& [id, v] : x) {
    MapPose& p = poses_[id];
    p.p_enu_m = Eigen::Vector3d(v[0], v[1], v[2]);
    p.q_enu_body = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized();
  }
  return Status::Ok();
}

}  // namespace canyon::tdla
