#include "estimator/tdla/cn0_template.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/geodesy.h"

namespace canyon::tdla {
namespace {

int BinOf(double elevation_rad) {
  const double deg = elevation_rad * kRadToDeg;
  return std::clamp(static_cast<int>(std::floor(deg / 10.0)), 0, Cn0Template::kBins - 1);
}

}  // namespace

Cn0Template::Cn0Template(double percentile, int min_samples, bool non_decreasing)
    : percentile_(std::clamp(percentile, 0.0, 100.0)), min_samples_(std::max(1, min_samples)),
      non_decreasing_(non_decreasing) {
  for (auto& h : hist_) h.assign(kCells, 0);
}

void Cn0Template::Add(double elevation_rad, double cn0_dbhz) {
  if (!std::isfinite(elevation_rad) || !std::isfinite(cn0_dbhz)) return;
  const int b = BinOf(elevation_rad);
  const int c = std::clamp(static_cast<int>(cn0_dbhz / kStepDb), 0, kCells - 1);
  ++hist_[b][c];
  ++count_[b];
}

std::optional<double> Cn0Template::BinValue(int bin) const {
  if (count_[bin] < min_samples_) return std::nullopt;
  const double target = percentile_ / 100.0 * count_[bin];
  int cum = 0;
  for (int c = 0; c < kCells; ++c) {
    cum += hist_[bin][c];
    if (cum >= target && cum > 0) return (c + 0.5) * kStepDb;
  }
  return (kCells - 0.5) * kStepDb;
}

std::optional<double> Cn0Template::At(double elevation_rad) const {
  if (!std::isfinite(elevation_rad)) return std::nullopt;
  const int b = BinOf(elevation_rad);
  std::optional<double> v;
  for (int d = 0; d < kBins && !v; ++d) {
    for (int s : {-1, 1}) {
      const int k = b + s * d;
      if (k < 0 || k >= kBins) continue;
      if ((v = BinValue(k))) break;
      if (d == 0) break;
    }
  }
  if (v && non_decreasing_) {
    for (int k = 0; k < b; ++k) {
      if (auto lower = BinValue(k)) v = std::max(*v, *lower);
    }
  }
  return v;
}

bool Cn0Template::Below(double elevation_rad, double cn0_dbhz, double margin_db) const {
  const std::optional<double> t = At(elevation_rad);
  return t && std::isfinite(cn0_dbhz) && cn0_dbhz < *t - margin_db;
}

}  // namespace canyon::tdla
