#include "core/evaluation/ambiguity_truth.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "core/evaluation/gnss_truth_key.h"
#include "core/evaluation/csv_table.h"

namespace canyon {
namespace {
constexpr int64_t kMatchNs = 50'000'000;  // 50 ms
}

char BandOfSignalCode(const std::string& code) {
  for (char c : code) {
    if (std::isdigit(static_cast<unsigned char>(c))) return c;
  }
  return 0;
}

Result<std::map<AmbiguityTruth::Key, AmbiguityTruth::Series>> AmbiguityTruth::ReadOne(
    const std::filesystem::path& csv) {
  auto table = CsvTable::Read(csv);
  if (!table.ok()) return table.error();
  const CsvTable& t = *table;
  const GnssTruthColumns cols = GnssTruthColumns::Of(t);
  const int c_amb = t.Column("ambiguity");
  if (!cols.ok() || c_amb < 0) {
    return BadInput("needs the columns week, tow, sat, ambiguity", csv.string(), 1);
  }
  std::map<Key, Series> out;
  for (size_t i = 0; i < t.rows().size(); ++i) {
    auto key = ReadGnssTruthKey(t, i, cols);
    if (!key.ok()) return key.error();
    auto amb = t.Integer(i, c_amb);
    if (!amb.ok()) return amb.error();
    out[{key->sat.Index(), key->band}].emplace_back(key->time.ns(), *amb);
  }
  for (auto& [k, s] : out) std::sort(s.begin(), s.end());
  return out;
}

Result<AmbiguityTruth> AmbiguityTruth::Load(const std::filesystem::path& rover_csv,
                                            const std::filesystem::path& base_csv) {
  AmbiguityTruth a;
  auto r = ReadOne(rover_csv);
  if (!r.ok()) return r.error();
  auto b = ReadOne(base_csv);
  if (!b.ok()) return b.error();
  a.rover_ = std::move(*r);
  a.base_ = std::move(*b);
  return a;
}

std::optional<int64_t> AmbiguityTruth::At(const std::map<Key, Series>& m, Key k, GpsTime t,
                                          bool latest) const {
  auto it = m.find(k);
  if (it == m.end() || it->second.empty()) return std::nullopt;
  const Series& s = it->second;
  const int64_t ns = t.ns();
  auto up = std::upper_bound(s.begin(), s.end(), std::make_pair(ns + kMatchNs, INT64_MAX));
  if (up == s.begin()) return std::nullopt;
  const auto& before = *(up - 1);  // latest row at or before t + 50 ms
  if (latest) return before.second;
  // Nearest within 50 ms.
  auto lo = std::lower_bound(s.begin(), s.end(), std::make_pair(ns - kMatchNs, INT64_MIN));
  const std::pair<int64_t, int64_t>* best = nullptr;
  for (auto p = lo; p != up; ++p) {
    if (!best || std::llabs(p->first - ns) < std::llabs(best->first - ns)) best = &*p;
  }
  if (!best) return std::nullopt;
  return best->second;
}

std::optional<int64_t> AmbiguityTruth::DdInteger(GpsTime t, const SatId& s, const SatId& w,
                                                 char band) const {
  const auto rs = At(rover_, {s.Index(), band}, t, false);
  const auto rw = At(rover_, {w.Index(), band}, t, false);
  const auto bs = At(base_, {s.Index(), band}, t, true);
  const auto bw = At(base_, {w.Index(), band}, t, true);
  if (!rs || !rw || !bs || !bw) return std::nullopt;
  return (*rs - *bs) - (*rw - *bw);
}

}  // namespace canyon
