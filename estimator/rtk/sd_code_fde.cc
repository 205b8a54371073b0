#include "estimator/rtk/sd_code_fde.h"

#include <cmath>
#include <map>
#include <utility>

#include <Eigen/Cholesky>

#include "estimator/dd/master_selection.h"
#include "estimator/spp/chi_square.h"

namespace canyon {
namespace {

struct Fit {
  bool ok = false;
  Eigen::Vector3d p;
  std::vector<int> rows;     // observation index per row
  Eigen::VectorXd v, var;    // post-fit residuals (m), variances (m^2)
  Eigen::MatrixXd Quu;       // covariance of u = W v: W - W H N^-1 H' W
  int unknowns = 0;
};

// Iterated weighted least squares over the rows allowed by `use`.
Fit Solve(const Eigen::Vector3d& p_start, const std::vector<bool>& use, bool qzss_with_gps,
          const RtkOptions& options, SdEpoch* e) {
  Fit f;
  f.p = p_start;
  const int n = static_cast<int>(e->obs.size());
  for (int iter = 0; iter < 10; ++iter) {
    UpdateRover(f.p, options, e);
    f.rows.clear();
    std::map<std::pair<int, int>, int> clock_col;
    for (int i = 0; i < n; ++i) {
      if (!use[i] || !e->above_mask[i] || !e->obs[i].has_code()) continue;
      f.rows.push_back(i);
      const std::pair<int, int> key{DdGroup(e->obs[i].sat.system, qzss_with_gps),
                                    e->obs[i].frequency};
      clock_col.emplace(key, 3 + static_cast<int>(clock_col.size()));
    }
    const int m = static_cast<int>(f.rows.size());
    f.unknowns = 3 + static_cast<int>(clock_col.size());
    if (m < f.unknowns + 1) return f;  // needs redundancy to test anything
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m, f.unknowns);
    Eigen::VectorXd y(m), w(m);
    f.var.resize(m);
    for (int k = 0; k < m; ++k) {
      const SdObservation& o = e->obs[f.rows[k]];
      H.block<1, 3>(k, 0) = -o.los_rover_ecef.transpose();
      H(k, clock_col.at({DdGroup(o.sat.system, qzss_with_gps), o.frequency})) = 1.0;
      y(k) = o.sd_code_m() - o.sd_range_m();
      f.var(k) = std::max(o.var_code_m2, 1e-6) * options.code_fde.sigma_scale *
                 options.code_fde.sigma_scale;
      w(k) = 1.0 / f.var(k);
    }
    const Eigen::MatrixXd N = H.transpose() * w.asDiagonal() * H;
    Eigen::LDLT<Eigen::MatrixXd> ldlt(N);
    if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-12) return f;
    const Eigen::VectorXd dx = ldlt.solve(H.transpose() * w.asDiagonal() * y);
    f.p += dx.head<3>();
    if (!f.p.allFinite()) return f;
    if (dx.head<3>().norm() < 1e-4 || iter == 9) {
      UpdateRover(f.p, options, e);
      Eigen::VectorXd y2(m);
      for (int k = 0; k < m; ++k) {
        const SdObservation& o = e->obs[f.rows[k]];
        y2(k) = o.sd_code_m() - o.sd_range_m();
      }
      // Clock estimate at the final point (position step ~0), residuals v = y2 - H_c c.
      const Eigen::VectorXd x2 = ldlt.solve(H.transpose() * w.asDiagonal() * y2);
      f.v = y2 - H * x2;
      const Eigen::MatrixXd WH = w.asDiagonal() * H;
      f.Quu = Eigen::MatrixXd(w.asDiagonal()) - WH * ldlt.solve(WH.transpose());
      f.ok = dx.head<3>().norm() < 1e-2;
      return f;
    }
  }
  return f;
}

}  // namespace

SdCodeFdeResult SdCodeFde(const Eigen::Vector3d& p_start, const RtkOptions& options,
                          SdEpoch* e) {
  SdCodeFdeResult out;
  const int n = static_cast<int>(e->obs.size());
  out.excluded.assign(n, false);
  std::vector<bool> use(n, true);
  if (e->excluded.size() == static_cast<size_t>(n)) {
    for (int i = 0; i < n; ++i) use[i] = !e->excluded[i];
  }
  const RtkCodeFdeOptions& o = options.code_fde;
  Eigen::Vector3d p = p_start;
  for (;;) {
    const Fit f = Solve(p, use, options.qzss_with_gps, options, e);
    if (!f.ok) break;
    const int m = static_cast<int>(f.rows.size());
    const int dof = m - f.unknowns;
    out.valid = true;
    out.p_ecef_m = f.p;
    out.num_rows = m;
    out.chi2 = 0.0;
    for (int k = 0; k < m; ++k) out.chi2 += f.v(k) * f.v(k) / f.var(k);
    out.chi2_threshold = ChiSquareQuantile(1.0 - o.alpha, dof);
    out.chi2_passed = out.chi2 <= out.chi2_threshold;
    if (out.chi2_passed || !o.enabled || out.num_excluded_sats >= o.max_exclusions) break;
    // The worst satellite: its rows (one per frequency, all delayed by a reflection) tested
    // together, T_s = u_S' Quu_SS^-1 u_S with u = W v (the generalised w-test; for one row it
    // is Baarda's w^2). The largest T among satellites with the same number of rows is the
    // likelihood-ratio choice; across row counts the smallest chi-square tail decides.
    const Eigen::VectorXd u = f.v.cwiseQuotient(f.var);
    std::map<SatId, std::vector<int>> rows_of;
    for (int k = 0; k < m; ++k) rows_of[e->obs[f.rows[k]].sat].push_back(k);
    int worst = -1;
    double worst_tail = 2.0, worst_t = -1.0;
    for (const auto& [sat, ks] : rows_of) {
      const int q = static_cast<int>(ks.size());
      Eigen::MatrixXd Q(q, q);
      Eigen::VectorXd us(q);
      for (int a2 = 0; a2 < q; ++a2) {
        us(a2) = u(ks[a2]);
        for (int b2 = 0; b2 < q; ++b2) Q(a2, b2) = f.Quu(ks[a2], ks[b2]);
      }
      Eigen::LDLT<Eigen::MatrixXd> lq(Q);
      if (lq.info() != Eigen::Success || lq.rcond() < 1e-9) continue;  // rows nothing checks
      const double t = us.dot(lq.solve(us));
      const double tail = 1.0 - ChiSquareCdf(t, q);
      if (tail < worst_tail || (tail == worst_tail && t > worst_t)) {
        worst_tail = tail;
        worst_t = t;
        worst = f.rows[ks[0]];
      }
    }
    if (worst < 0) break;
    // Rows left after removing every row of that satellite must keep the redundancy.
    std::vector<bool> trial = use;
    int left = 0;
    for (int i = 0; i < n; ++i) {
      if (e->obs[i].sat == e->obs[worst].sat) trial[i] = false;
    }
    for (int r : f.rows) left += trial[r] ? 1 : 0;
    if (left - f.unknowns < o.min_redundancy) break;
    for (int i = 0; i < n; ++i) {
      if (use[i] && !trial[i]) out.excluded[i] = true;
    }
    use = std::move(trial);
    ++out.num_excluded_sats;
    p = f.p;
  }
  UpdateRover(out.valid ? out.p_ecef_m : p_start, options, e);
  return out;
}

}  // namespace canyon
