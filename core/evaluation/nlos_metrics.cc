#include "core/evaluation/nlos_metrics.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>

#include "core/evaluation/ambiguity_truth.h"
#include "core/evaluation/gnss_truth_key.h"
#include "core/evaluation/csv_table.h"

namespace canyon {
namespace {

constexpr int64_t kMatchNs = 50'000'000;

enum class TruthClass { kLos, kMultipath, kNlos, kFoliage, kBlocked, kOther };

TruthClass ParseClass(const std::string& s) {
  if (s == "los") return TruthClass::kLos;
  if (s == "multipath") return TruthClass::kMultipath;
  if (s == "nlos") return TruthClass::kNlos;
  if (s == "foliage") return TruthClass::kFoliage;
  if (s == "blocked") return TruthClass::kBlocked;
  return TruthClass::kOther;
}

struct Entry {
  TruthClass cls = TruthClass::kOther;
  char band = 0;
};

}  // namespace

Result<NlosScores> ScoreNlos(const std::vector<SatelliteRow>& rows,
                             const std::filesystem::path& truth_gnss_csv) {
  auto table = CsvTable::Read(truth_gnss_csv);
  if (!table.ok()) return table.error();
  const CsvTable& t = *table;
  const GnssTruthColumns cols = GnssTruthColumns::Of(t);
  const int c_cls = t.Column("class");
  if (!cols.ok() || c_cls < 0) {
    return BadInput("needs the columns week, tow, sat, class", truth_gnss_csv.string(), 1);
  }
  // time ns -> satellite index -> class of the lowest band.
  std::map<int64_t, std::map<int, Entry>> truth;
  for (size_t i = 0; i < t.rows().size(); ++i) {
    auto key = ReadGnssTruthKey(t, i, cols);
    if (!key.ok()) return key.error();
    const auto& row = t.rows()[i];
    if (c_cls >= static_cast<int>(row.size())) {
      return BadInput("row too short", truth_gnss_csv.string(), t.LineOf(i));
    }
    Entry& e = truth[key->time.ns()][key->sat.Index()];
    if (e.band == 0 || key->band < e.band) e = {ParseClass(row[c_cls]), key->band};
  }
  NlosScores s;
  for (const SatelliteRow& r : rows) {
    const int64_t ns = r.time.ns();
    auto it = truth.lower_bound(ns - kMatchNs);
    auto best = truth.end();
    for (; it != truth.end() && it->first <= ns + kMatchNs; ++it) {
      if (best == truth.end() || std::llabs(it->first - ns) < std::llabs(best->first - ns)) {
        best = it;
      }
    }
    if (best == truth.end()) {
      ++s.unmatched_rows;
      continue;
    }
    auto e = best->second.find(r.sat.Index());
    if (e == best->second.end()) {
      ++s.unmatched_rows;
      continue;
    }
    switch (e->second.cls) {
      case TruthClass::kNlos:
        (r.nlos_flag ? s.true_positives : s.false_negatives)++;
        break;
      case TruthClass::kLos:
      case TruthClass::kMultipath:
        (r.nlos_flag ? s.false_positives : s.true_negatives)++;
        break;
      case TruthClass::kFoliage:
        ++s.foliage_rows;
        s.foliage_flagged += r.nlos_flag;
        break;
      default:
        break;
    }
  }
  if (s.true_positives + s.false_positives > 0) {
    s.precision = static_cast<double>(s.true_positives) / (s.true_positives + s.false_positives);
  }
  if (s.true_positives + s.false_negatives > 0) {
    s.recall = static_cast<double>(s.true_positives) / (s.true_positives + s.false_negatives);
  }
  if (s.precision && s.recall) {
    const double sum = *s.precision + *s.recall;
    s.f1 = sum > 0 ? 2.0 * *s.precision * *s.recall / sum : 0.0;
  }
  if (s.foliage_rows > 0) {
    s.foliage_excluded_rate = static_cast<double>(s.foliage_flagged) / s.foliage_rows;
  }
  return s;
}

Result<std::optional<double>> MeanAdop(const std::filesystem::path& epochs_csv) {
  auto table = CsvTable::Read(epochs_csv);
  if (!table.ok()) return table.error();
  const int c = table->Column("adop_cycles");
  if (c < 0) return std::optional<double>{};
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < table->rows().size(); ++i) {
    auto v = table->Number(i, c);
    if (!v.ok()) return v.error();
    if (*v > 0) {
      sum += *v;
      ++n;
    }
  }
  if (n == 0) return std::optional<double>{};
  return std::optional<double>(sum / n);
}

std::optional<double> TimeToFirstFix(const std::vector<EpochJudgement>& epochs) {
  const EpochJudgement* first = nullptr;
  for (const EpochJudgement& e : epochs) {
    if (e.quality <= 0) continue;
    if (first == nullptr) first = &e;
    if (e.quality == 1) return e.time - first->time;
  }
  return std::nullopt;
}

}  // namespace canyon
