// Solution metrics against truth (docs/evaluation.md). Fractions are 0..1, errors in m.
//
//   epochs        rover epochs (the denominator; from the dataset's rover RINEX, or the truth
//                 epochs when no rover file is known)
//   fix_rate      fixed epochs / epochs
//   wrong_fix_rate wrong fixed epochs / fixed epochs (0 when nothing fixed)
//   availability  epochs with any solution / epochs
//   err2d_*, err3d_* mean, max and (population) standard deviation of the horizontal and 3D
//                 antenna errors over the solution epochs that have truth, any quality.
// A fixed epoch is wrong when one of its DD integers differs from the true one (when the run
// gave integers and the truth has them), otherwise when its 3D error exceeds
// wrong_fix_error_m (10 cm).
// Later metrics (NLOS precision/recall/F1, ADOP, TTFF, RTE) have optional slots: they are
// written only when computed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/gnss_time.h"

namespace canyon {

struct EvaluationOptions {
  double wrong_fix_error_m = 0.10;
  double time_tolerance_s = 0.005;  // solution epoch vs truth sample / rover epoch
  double truth_max_gap_s = 1.5;     // interpolate truth only across gaps up to this
};

// One solution epoch, judged.
struct EpochJudgement {
  GpsTime time;
  int quality = 0;            // RTKLIB Q
  bool has_truth = false;
  double err2d_m = 0.0;
  double err3d_m = 0.0;
  int integer_checks = 0;     // DD integers compared with truth
  int integer_errors = 0;     // of those, wrong
  bool wrong_fix = false;     // set by JudgeFixes
};

struct ErrorStats {
  int count = 0;
  double mean = 0.0, max = 0.0, std = 0.0, rms = 0.0;
};
ErrorStats ComputeErrorStats(const std::vector<double>& errors);

struct Metrics {
  int epochs = 0;
  std::string epochs_source;  // "rover_obs" or "truth"
  int solution_epochs = 0;    // with any solution
  int fixed_epochs = 0, float_epochs = 0, other_epochs = 0;
  int wrong_fixed_epochs = 0;
  int fixed_judged_by_integers = 0;  // the rest by the 3D error rule
  int epochs_with_truth = 0;
  double fix_rate = 0.0, wrong_fix_rate = 0.0, availability = 0.0;
  ErrorStats err2d, err3d, err3d_fixed;
  // Later metrics.
  std::optional<double> nlos_precision, nlos_recall, nlos_f1, foliage_excluded_rate;
  std::optional<double> adop_mean, ttff_s, rte_percent;
  std::optional<double> rre_deg_per_100m;  // core/evaluation/relative_error.h
};

// Decides wrong_fix for each fixed epoch (integers when checked, else the 3D error rule).
void JudgeFixes(const EvaluationOptions& options, std::vector<EpochJudgement>* epochs);

// `rover_epochs` the denominator.
Metrics ComputeMetrics(const std::vector<EpochJudgement>& epochs, int rover_epochs,
                       const std::string& epochs_source);

nlohmann::json MetricsToJson(const Metrics& m);

// judged_epochs.csv (`canyon evaluate --epochs`): one row per solution epoch,
// week,tow,quality,has_truth,err2d_m,err3d_m,integer_checks,integer_errors,wrong_fix.
std::string JudgedEpochsCsv(const std::vector<EpochJudgement>& epochs);

}  // namespace canyon
