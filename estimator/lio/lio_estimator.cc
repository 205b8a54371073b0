#include "estimator/lio/lio_estimator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include <ceres/ceres.h>

#include "core/geodesy.h"
#include "estimator/lidar/deskew.h"
#include "estimator/lidar/local_map.h"
#include "estimator/lidar/plane_features.h"
#include "estimator/lidar/point_to_plane_factor.h"
#include "estimator/lidar/scan_to_map.h"
#include "estimator/lio/imu_factor.h"
#include "estimator/lio/marginalization.h"
#include "estimator/lio/pose_manifold.h"
#include "estimator/lio/so3.h"

namespace canyon::lio {
namespace {

// Stage timings in CPU time of this thread (run.json): on a shared machine the wall clock also
// counts the time other processes held the core.
struct Clock {
  using time_point = double;
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};
double Since(Clock::time_point t0) {
  return Clock::now() - t0;
}

// Prior of the first keyframe: r = diag(1/sigma) [p - p0; 2 vec(q0^-1 q); sb - sb0].
struct InitialPrior {
  KeyframeState x0;
  Eigen::Matrix<double, 15, 1> inv_sigma;
  template <typename T>
  bool operator()(const T* pose, const T* sb, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = (pose[k] - T(x0.pose[k])) * T(inv_sigma[k]);
    const Eigen::Quaternion<T> q0(T(x0.pose[6]), T(x0.pose[3]), T(x0.pose[4]), T(x0.pose[5]));
    const Eigen::Quaternion<T> q(pose[6], pose[3], pose[4], pose[5]);
    const Eigen::Quaternion<T> e = q0.conjugate() * q;
    r[3] = T(2.0) * e.x() * T(inv_sigma[3]);
    r[4] = T(2.0) * e.y() * T(inv_sigma[4]);
    r[5] = T(2.0) * e.z() * T(inv_sigma[5]);
    for (int k = 0; k < 9; ++k) r[6 + k] = (sb[k] - T(x0.speed_bias[k])) * T(inv_sigma[6 + k]);
    return true;
  }
};

}  // namespace

struct LioEstimator::Frame {
  int64_t id = 0;
  KeyframeState state;
  std::vector<Eigen::Vector3d> factor_features_lidar;  // subsample used for factors
  std::vector<Eigen::Vector3d> map_features_lidar;     // all features (map)
  std::vector<std::unique_ptr<ceres::CostFunction>> lidar_costs;
  std::shared_ptr<ImuPreintegration> pre;  // from the previous keyframe
  std::unique_ptr<ceres::CostFunction> imu_cost;
  int matches = 0;
};

struct LioEstimator::Impl {
  lidar::LocalFeatureMap map;
  std::deque<int64_t> map_ids;
  std::deque<std::unique_ptr<Frame>> window;
  std::shared_ptr<MarginalizationInfo> prior_info;
  std::unique_ptr<ceres::CostFunction> prior_cost;
  std::unique_ptr<ceres::CostFunction> initial_prior_cost;
  std::unique_ptr<ceres::Manifold> manifold{PoseManifold()};
  std::unique_ptr<ceres::LossFunction> lidar_loss;
  std::unique_ptr<ceres::LossFunction> coarse_loss;  // rounds before the last
  explicit Impl(const LioOptions& o) : map(o.map) {
    lidar_loss = MakeRobustLoss(o.lidar_loss, o.lidar_loss_scale);
    coarse_loss = o.coarse_rounds_huber ? MakeRobustLoss(RobustLoss::kHuber, o.lidar_loss_scale)
                                        : MakeRobustLoss(o.lidar_loss, o.lidar_loss_scale);
  }
};

LioEstimator::LioEstimator(const LioOptions& options, std::vector<imu::ImuSample> imu,
                           const Eigen::Vector3d& g_enu, const Eigen::Vector3d& w_ie_enu)
    : options_(options), g_enu_(g_enu),
      w_ie_enu_(options.earth_rotation ? w_ie_enu : Eigen::Vector3d::Zero()),
      impl_(std::make_unique<Impl>(options)) {
  // Clean the IMU stream: increasing times, finite values; count gaps.
  for (imu::ImuSample& s : imu) {
    if (!s.w_body_radps.allFinite() || !s.f_body_mps2.allFinite()) {
      ++stats_.imu_nonfinite_samples;
      continue;
    }
    if (!imu_.empty() && !(s.time > imu_.back().time)) {
      ++stats_.imu_backwards_samples;
      continue;
    }
    if (!imu_.empty() && s.time - imu_.back().time > options_.max_imu_gap_s) ++stats_.imu_gaps;
    imu_.push_back(s);
  }
  if (imu_.size() >= 2) {
    std::vector<double> dts;
    for (size_t k = 1; k < imu_.size(); ++k) dts.push_back(imu_[k].time - imu_[k - 1].time);
    std::nth_element(dts.begin(), dts.begin() + static_cast<long>(dts.size() / 2), dts.end());
    imu_nominal_dt_s_ = dts[dts.size() / 2];
  }
}

LioEstimator::~LioEstimator() = default;

std::shared_ptr<ImuPreintegration> LioEstimator::Preintegrate(const KeyframeState& from,
                                                              GpsTime t1) const {
  const Eigen::Vector3d w_ie_b = from.q_enu_body().conjugate() * w_ie_enu_;
  auto pre = std::make_shared<ImuPreintegration>(from.ba_mps2(), from.bg_radps(),
                                                 options_.imu_noise, w_ie_b);
  const GpsTime t0 = from.t;
  if (!(t1 > t0) || imu_.empty()) return pre;
  // Sample k is the mean over (t_{k-1}, t_k]; the first sample covers one nominal interval.
  auto it = std::upper_bound(imu_.begin(), imu_.end(), t0,
                             [](GpsTime t, const imu::ImuSample& s) { return t < s.time; });
  GpsTime covered = t0;
  for (; it != imu_.end() && covered < t1; ++it) {
    const GpsTime seg_end = std::min(it->time, t1);
    const double dt = seg_end - covered;
    if (dt > 0) pre->Integrate(dt, it->f_body_mps2, it->w_body_radps);
    covered = seg_end;
  }
  if (covered < t1) {  // past the last sample: hold it
    const imu::ImuSample& last = it == imu_.end() ? imu_.back() : *it;
    pre->Integrate(t1 - covered, last.f_body_mps2, last.w_body_radps);
  }
  return pre;
}

KeyframeState LioEstimator::PredictFrom(const KeyframeState& from, const ImuPreintegration& pre,
                                        GpsTime t1) const {
  KeyframeState s = from;
  s.t = t1;
  Eigen::Vector3d p, v;
  Eigen::Quaterniond q;
  pre.Predict(from.p_enu_m(), from.q_enu_body(), from.v_enu_mps(), from.ba_mps2(),
              from.bg_radps(), g_enu_, &p, &q, &v);
  s.p_enu_m() = p;
  s.q_enu_body() = q;
  s.v_enu_mps() = v;
  return s;
}

void LioEstimator::Initialize(const KeyframeState& init) { init_ = init; }

namespace {
WindowFrame ViewOf(int64_t id, KeyframeState* s) {
  return WindowFrame{id, s->t, s->pose.data(), s->speed_bias.data()};
}
}  // namespace

std::vector<WindowFrame> LioEstimator::WindowFrames(Frame* current) const {
  std::vector<WindowFrame> v;
  for (const auto& k : impl_->window) v.push_back(ViewOf(k->id, &k->state));
  if (current != nullptr) v.push_back(ViewOf(current->id, &current->state));
  return v;
}

void LioEstimator::SetInitialPrior(Frame* f) {
  auto* prior = new InitialPrior{f->state, {}};
  const double s[5] = {options_.init_position_sigma_m, options_.init_rotation_sigma_rad,
                       options_.init_velocity_sigma_mps, options_.init_ba_sigma_mps2,
                       options_.init_bg_sigma_radps};
  for (int k = 0; k < 15; ++k) prior->inv_sigma[k] = 1.0 / s[k / 3];
  impl_->initial_prior_cost.reset(
      new ceres::AutoDiffCostFunction<InitialPrior, 15, 7, 9>(prior));
  // Through MarginalizationInfo (nothing dropped), so the window always has one prior type.
  auto info = std::make_shared<MarginalizationInfo>();
  info->SetBlock(f->state.pose.data(), 7, impl_->manifold.get());
  info->AddFactor(impl_->initial_prior_cost.get(), nullptr,
                  {f->state.pose.data(), f->state.speed_bias.data()});
  info->Marginalize({});
  impl_->prior_info = info;
  impl_->prior_cost.reset(CreateMarginalizationPrior(info));
}

void LioEstimator::AddLidarFactors(Frame* f) {
  f->lidar_costs.clear();
  const auto obs = lidar::FindCorrespondences(f->state.pose, f->factor_features_lidar,
                                              options_.extrinsic, impl_->map,
                                              options_.max_match_distance_m, options_.lidar_sigma_m);
  for (const auto& o : obs) {
    f->lidar_costs.emplace_back(lidar::CreatePointToPlaneCost(o, options_.extrinsic));
  }
  f->matches = static_cast<int>(obs.size());
  if (extension_ != nullptr) extension_->OnLidarMatches(ViewOf(f->id, &f->state), obs);
}

void LioEstimator::Solve(Frame* current, bool final_round) {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.enable_fast_removal = false;
  ceres::Problem problem(po);
  std::vector<Frame*> frames;
  for (auto& k : impl_->window) frames.push_back(k.get());
  if (current != nullptr) frames.push_back(current);
  for (Frame* f : frames) {
    problem.AddParameterBlock(f->state.pose.data(), 7, impl_->manifold.get());
    problem.AddParameterBlock(f->state.speed_bias.data(), 9);
  }
  problem.AddResidualBlock(impl_->prior_cost.get(), nullptr, impl_->prior_info->kept_blocks());
  for (size_t k = 1; k < frames.size(); ++k) {
    if (!frames[k]->imu_cost) continue;
    problem.AddResidualBlock(frames[k]->imu_cost.get(), nullptr, frames[k - 1]->state.pose.data(),
                             frames[k - 1]->state.speed_bias.data(), frames[k]->state.pose.data(),
                             frames[k]->state.speed_bias.data());
  }
  for (Frame* f : frames) {
    for (auto& c : f->lidar_costs) {
      problem.AddResidualBlock(c.get(), (final_round ? impl_->lidar_loss : impl_->coarse_loss).get(),
                               f->state.pose.data());
    }
  }
  std::vector<WindowFrame> views;
  if (extension_ != nullptr) {
    views = WindowFrames(current);
    extension_->AddToProblem(&problem, views);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = options_.sparse_linear_solver ? ceres::SPARSE_NORMAL_CHOLESKY
                                                        : ceres::DENSE_NORMAL_CHOLESKY;
  so.max_num_iterations = options_.solver_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  for (Frame* f : frames) f->state.q_enu_body().normalize();
  if (extension_ != nullptr) extension_->AfterSolve(&problem, views, final_round);
}

void LioEstimator::Repropagate(Frame* f, const KeyframeState& from) {
  if (!f->pre) return;
  const bool ba = (from.ba_mps2() - f->pre->linearized_ba()).norm() > options_.repropagate_ba_mps2;
  const bool bg = (from.bg_radps() - f->pre->linearized_bg()).norm() > options_.repropagate_bg_radps;
  if (!ba && !bg) return;
  f->pre->Repropagate(from.ba_mps2(), from.bg_radps());
  ++stats_.repropagations;
}

void LioEstimator::MarginalizeOldest() {
  auto& w = impl_->window;
  if (w.size() < 2) return;
  Frame* old = w[0].get();
  Frame* next = w[1].get();
  auto info = std::make_shared<MarginalizationInfo>();
  for (Frame* f : {old, next}) info->SetBlock(f->state.pose.data(), 7, impl_->manifold.get());
  info->AddFactor(impl_->prior_cost.get(), nullptr, impl_->prior_info->kept_blocks());
  if (next->imu_cost) {
    info->AddFactor(next->imu_cost.get(), nullptr,
                    {old->state.pose.data(), old->state.speed_bias.data(),
                     next->state.pose.data(), next->state.speed_bias.data()});
  }
  for (auto& c : old->lidar_costs) info->AddFactor(c.get(), impl_->lidar_loss.get(), {old->state.pose.data()});
  std::vector<const double*> drop = {old->state.pose.data(), old->state.speed_bias.data()};
  const WindowFrame old_view = ViewOf(old->id, &old->state);
  if (extension_ != nullptr) extension_->Marginalize(old_view, info.get(), &drop);
  const bool ok = info->Marginalize(drop);
  if (extension_ != nullptr) extension_->OnMarginalized(old_view, ok);
  if (!ok) return;
  impl_->prior_cost.reset(CreateMarginalizationPrior(info));
  impl_->prior_info = info;
  next->imu_cost.reset();
  w.pop_front();
  ++stats_.marginalisations;
}

void LioEstimator::MakeKeyframe(std::unique_ptr<Frame> f) {
  auto t0 = Clock::now();
  const Eigen::Isometry3d T = lidar::PoseToIsometry(f->state.pose.data()) * options_.extrinsic.T_body_lidar();
  std::vector<Eigen::Vector3d> enu;
  enu.reserve(f->map_features_lidar.size());
  for (const auto& p : f->map_features_lidar) enu.push_back(T * p);
  impl_->map_ids.push_back(f->id);
  std::vector<int64_t> map_drop;
  while (static_cast<int>(impl_->map_ids.size()) > options_.map_keyframes) {
    map_drop.push_back(impl_->map_ids.front());
    impl_->map_ids.pop_front();
  }
  impl_->map.Update(f->id, std::move(enu), map_drop);  // one k-d tree rebuild
  f->map_features_lidar.clear();
  f->map_features_lidar.shrink_to_fit();
  stats_.map_s += Since(t0);
  impl_->window.push_back(std::move(f));
  ++stats_.keyframes;
  t0 = Clock::now();
  while (static_cast<int>(impl_->window.size()) > options_.window_keyframes) MarginalizeOldest();
  stats_.marginalisation_s += Since(t0);
}

std::optional<LioFrame> LioEstimator::ProcessSweep(lidar::ScanCloud cloud) {
  ++stats_.sweeps;
  if (!init_) return std::nullopt;
  // Bad input: non-finite points, empty sweeps, time going backwards, no IMU.
  const size_t before = cloud.points.size();
  std::erase_if(cloud.points, [](const lidar::ScanPoint& p) {
    return !p.p_lidar_m.allFinite() || !std::isfinite(p.time_offset_s);
  });
  stats_.nan_points_dropped += static_cast<int>(before - cloud.points.size());
  if (cloud.points.size() < 100) {
    ++stats_.skipped_empty_sweeps;
    return std::nullopt;
  }
  if (cloud.start_gpst_ns <= last_sweep_start_ns_) {
    ++stats_.skipped_backwards_sweeps;
    return std::nullopt;
  }
  const GpsTime t_start = GpsTime::FromNs(cloud.start_gpst_ns);
  const GpsTime t_end = t_start.PlusNs(static_cast<int64_t>(std::llround(cloud.sweep_period_s * 1e9)));
  if (imu_.empty() || t_end - imu_.back().time > options_.max_imu_gap_s ||
      imu_.front().time - t_start > 1.0) {
    ++stats_.skipped_sweeps_without_imu;
    return std::nullopt;
  }
  const KeyframeState& base = impl_->window.empty() ? *init_ : impl_->window.back()->state;
  if (!(t_end > base.t)) {
    ++stats_.skipped_backwards_sweeps;
    return std::nullopt;
  }
  last_sweep_start_ns_ = cloud.start_gpst_ns;

  // Predicted motion over the sweep (deskew), then features.
  auto t0 = Clock::now();
  auto pre = Preintegrate(base, t_end);
  KeyframeState predicted = PredictFrom(base, *pre, t_end);
  KeyframeState at_start = base;
  if (t_start > base.t) at_start = PredictFrom(base, *Preintegrate(base, t_start), t_start);
  const Eigen::Isometry3d T_bl = options_.extrinsic.T_body_lidar();
  const Eigen::Isometry3d Ts = lidar::PoseToIsometry(at_start.pose.data()) * T_bl;
  const Eigen::Isometry3d Te = lidar::PoseToIsometry(predicted.pose.data()) * T_bl;
  const double T = t_end - t_start;
  const Eigen::Vector3d v_l = Ts.linear().transpose() * (Te.translation() - Ts.translation()) / T;
  const Eigen::Vector3d w_l =
      LogQ(Eigen::Quaterniond(Ts.linear().transpose() * Te.linear())) / T;
  lidar::DeskewOptions dopt;
  const lidar::ScanCloud deskewed =
      lidar::Deskew(cloud, lidar::ConstantVelocityMotion(Ts, v_l, w_l), dopt);
  stats_.deskew_s += Since(t0);
  t0 = Clock::now();
  const lidar::PlanarFeatures feats = lidar::ExtractPlanarFeatures(deskewed, options_.features);
  stats_.features_s += Since(t0);

  auto f = std::make_unique<Frame>();
  f->id = next_id_++;
  f->state = predicted;
  const size_t n = feats.points_lidar_m.size();
  auto subsample = [&feats, n](size_t want, std::vector<Eigen::Vector3d>* out) {
    if (n <= want) {
      *out = feats.points_lidar_m;
    } else {
      for (size_t k = 0; k < want; ++k) out->push_back(feats.points_lidar_m[k * n / want]);
    }
  };
  subsample(static_cast<size_t>(options_.max_map_features), &f->map_features_lidar);
  subsample(static_cast<size_t>(options_.max_factor_features), &f->factor_features_lidar);
  ++stats_.frames;
  LioFrame out;
  out.time = t_end;
  out.features = static_cast<int>(n);

  // The deskewed sweep for an extension's keyframe map (LiDAR frame).
  auto sweep_points = [this, &deskewed](bool keyframe) {
    std::vector<Eigen::Vector3d> pts;
    if (extension_ == nullptr || !keyframe) return pts;
    pts.reserve(deskewed.points.size());
    for (const auto& p : deskewed.points) pts.push_back(p.p_lidar_m);
    return pts;
  };
  if (impl_->window.empty()) {  // the first frame: the initial pose, propagated to t_end
    if (extension_ != nullptr) extension_->EndFrame(ViewOf(f->id, &f->state), true, sweep_points(true));
    SetInitialPrior(f.get());
    out.state = f->state;
    out.keyframe = true;
    MakeKeyframe(std::move(f));
    return out;
  }

  f->pre = pre;
  f->imu_cost.reset(CreateImuFactor(pre, g_enu_));
  if (extension_ != nullptr) extension_->BeginFrame(WindowFrames(nullptr), ViewOf(f->id, &f->state));
  for (int round = 0; round < options_.registration_rounds; ++round) {
    t0 = Clock::now();
    AddLidarFactors(f.get());
    stats_.correspondences_s += Since(t0);
    if (f->matches < options_.min_matches) {
      f->lidar_costs.clear();
      if (round == 0) ++stats_.imu_only_frames;
    }
    t0 = Clock::now();
    Solve(f.get(), f->lidar_costs.empty() || round + 1 == options_.registration_rounds);
    stats_.optimisation_s += Since(t0);
    if (f->lidar_costs.empty()) break;
  }
  // Repropagate the window's preintegrations whose start bias moved far.
  for (size_t k = 1; k < impl_->window.size(); ++k) {
    Repropagate(impl_->window[k].get(), impl_->window[k - 1]->state);
  }
  Repropagate(f.get(), impl_->window.back()->state);

  out.state = f->state;
  out.matches = f->matches;
  const KeyframeState& last = impl_->window.back()->state;
  const double moved = (f->state.p_enu_m() - last.p_enu_m()).norm();
  const double turned =
      LogQ(last.q_enu_body().conjugate() * f->state.q_enu_body()).norm() * kRadToDeg;
  const bool key = moved >= options_.keyframe_translation_m ||
                   turned >= options_.keyframe_rotation_deg ||
                   (f->state.t - last.t) >= options_.keyframe_interval_s;
  if (extension_ != nullptr) extension_->EndFrame(ViewOf(f->id, &f->state), key, sweep_points(key));
  if (key) {
    out.keyframe = true;
    MakeKeyframe(std::move(f));
  }
  return out;
}

}  // namespace canyon::lio
