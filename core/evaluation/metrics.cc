#include "core/evaluation/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace canyon {

ErrorStats ComputeErrorStats(const std::vector<double>& e) {
  ErrorStats s;
  s.count = static_cast<int>(e.size());
  if (e.empty()) return s;
  double sum = 0.0, sum_sq = 0.0;
  for (double v : e) {
    sum += v;
    sum_sq += v * v;
    s.max = std::max(s.max, v);
  }
  s.mean = sum / s.count;
  s.rms = std::sqrt(sum_sq / s.count);
  double var = 0.0;
  for (double v : e) var += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(var / s.count);
  return s;
}

void JudgeFixes(const EvaluationOptions& options, std::vector<EpochJudgement>* epochs) {
  for (EpochJudgement& e : *epochs) {
    e.wrong_fix = false;
    if (e.quality != 1) continue;
    if (e.integer_checks > 0) {
      e.wrong_fix = e.integer_errors > 0;
    } else {
      e.wrong_fix = e.has_truth && e.err3d_m > options.wrong_fix_error_m;
    }
  }
}

Metrics ComputeMetrics(const std::vector<EpochJudgement>& epochs, int rover_epochs,
                       const std::string& epochs_source) {
  Metrics m;
  m.epochs = rover_epochs;
  m.epochs_source = epochs_source;
  std::vector<double> e2, e3, e3f;
  for (const EpochJudgement& e : epochs) {
    if (e.quality <= 0) continue;
    ++m.solution_epochs;
    if (e.quality == 1) {
      ++m.fixed_epochs;
      if (e.wrong_fix) ++m.wrong_fixed_epochs;
      if (e.integer_checks > 0) ++m.fixed_judged_by_integers;
    } else if (e.quality == 2) {
      ++m.float_epochs;
    } else {
      ++m.other_epochs;
    }
    if (e.has_truth) {
      ++m.epochs_with_truth;
      e2.push_back(e.err2d_m);
      e3.push_back(e.err3d_m);
      if (e.quality == 1) e3f.push_back(e.err3d_m);
    }
  }
  if (m.epochs > 0) {
    m.fix_rate = static_cast<double>(m.fixed_epochs) / m.epochs;
    m.availability = std::min(1.0, static_cast<double>(m.solution_epochs) / m.epochs);
  }
  if (m.fixed_epochs > 0) {
    m.wrong_fix_rate = static_cast<double>(m.wrong_fixed_epochs) / m.fixed_epochs;
  }
  m.err2d = ComputeErrorStats(e2);
  m.err3d = ComputeErrorStats(e3);
  m.err3d_fixed = ComputeErrorStats(e3f);
  return m;
}

std::string JudgedEpochsCsv(const std::vector<EpochJudgement>& epochs) {
  std::string out =
      "week,tow,quality,has_truth,err2d_m,err3d_m,integer_checks,integer_errors,wrong_fix\n";
  char buf[160];
  for (const EpochJudgement& e : epochs) {
    std::snprintf(buf, sizeof(buf), "%d,%.3f,%d,%d,%.4f,%.4f,%d,%d,%d\n", e.time.week(),
                  e.time.tow_s(), e.quality, e.has_truth ? 1 : 0, e.has_truth ? e.err2d_m : 0.0,
                  e.has_truth ? e.err3d_m : 0.0, e.integer_checks, e.integer_errors,
                  e.wrong_fix ? 1 : 0);
    out += buf;
  }
  return out;
}

nlohmann::json MetricsToJson(const Metrics& m) {
  nlohmann::json j;
  j["epochs"] = m.epochs;
  j["epochs_source"] = m.epochs_source;
  j["fix_rate"] = m.fix_rate;
  j["wrong_fix_rate"] = m.wrong_fix_rate;
  j["availability"] = m.availability;
  j["err2d_mean"] = m.err2d.mean;
  j["err2d_max"] = m.err2d.max;
  j["err2d_std"] = m.err2d.std;
  j["err2d_rms"] = m.err2d.rms;
  j["err3d_mean"] = m.err3d.mean;
  j["err3d_max"] = m.err3d.max;
  j["err3d_std"] = m.err3d.std;
  j["err3d_rms"] = m.err3d.rms;
  j["err3d_fixed_mean"] = m.err3d_fixed.mean;
  j["err3d_fixed_max"] = m.err3d_fixed.max;
  j["solution_epochs"] = m.solution_epochs;
  j["fixed_epochs"] = m.fixed_epochs;
  j["float_epochs"] = m.float_epochs;
  j["other_epochs"] = m.other_epochs;
  j["wrong_fixed_epochs"] = m.wrong_fixed_epochs;
  j["fixed_judged_by_integers"] = m.fixed_judged_by_integers;
  j["epochs_with_truth"] = m.epochs_with_truth;
  auto opt = [&j](const char* k, const std::optional<double>& v) {
    if (v) j[k] = *v;
  };
  opt("nlos_precision", m.nlos_precision);
  opt("nlos_recall", m.nlos_recall);
  opt("nlos_f1", m.nlos_f1);
  opt("foliage_excluded_rate", m.foliage_excluded_rate);
  opt("adop_mean", m.adop_mean);
  opt("ttff_s", m.ttff_s);
  opt("rte_percent", m.rte_percent);
  opt("rre_deg_per_100m", m.rre_deg_per_100m);
  return j;
}

}  // namespace canyon
