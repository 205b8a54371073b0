// C/N0 template of line-of-sight signals per elevation bin, learned on the run (our addition to
// the paper's NLOS detection; docs/tdla.md).
//
// The NLOS map's open-topped wall columns (nlos_map.h) are a guess above what the LiDAR saw:
// the building may end below the line of sight. A satellite blocked only there is called NLOS
// when its C/N0 is also low, i.e. below the template of its elevation bin minus a margin.
// The template of a bin is a percentile (default 75th) of the C/N0 of the signals the map
// found clear, so it follows the receiver and antenna at hand (no datasheet level); NLOS
// signals the map misses among them pull a high percentile down little. A bin with too few
// samples borrows the nearest bin that has enough. With `non_decreasing` the template of a bin
// is at least that of every filled lower bin: a line-of-sight signal's C/N0 rises with
// elevation (antenna gain, shorter path through the atmosphere), and a high bin holding only a
// few satellites, one of them an NLOS signal the map misses, would otherwise sit too low.
#pragma once

#include <array>
#include <optional>
#include <vector>

namespace canyon::tdla {

class Cn0Template {
 public:
  static constexpr int kBins = 9;  // 10 deg elevation bins, 0..90 deg
  Cn0Template(double percentile, int min_samples, bool non_decreasing = false);
  void Add(double elevation_rad, double cn0_dbhz);
  // The template at this elevation (dB-Hz); nullopt until some bin has min_samples.
  std::optional<double> At(double elevation_rad) const;
  // True when the template at this elevation is known, cn0_dbhz is reported (finite) and lies
  // more than margin_db below it.
  bool Below(double elevation_rad, double cn0_dbhz, double margin_db) const;

 private:
  static constexpr double kStepDb = 0.25;
  static constexpr int kCells = 256;  // 0 .. 64 dB-Hz
  std::optional<double> BinValue(int bin) const;
  double percentile_;
  int min_samples_;
  bool non_decreasing_;
  std::array<std::vector<int>, kBins> hist_;
  std::array<int, kBins> count_{};
};

}  // namespace canyon::tdla
