// The key of a row of DATASET/truth/gnss.csv (or gnss_base.csv): its epoch time, satellite and
// band, from the columns week, tow, sat and (optional) signal, found by name. One reader for
// the evaluator's NLOS scores, its true integers and `canyon oracle`.
#pragma once

#include <cstddef>

#include "core/error.h"
#include "core/evaluation/csv_table.h"
#include "core/gnss_time.h"
#include "core/sat_id.h"

namespace canyon {

struct GnssTruthColumns {
  int week = -1, tow = -1, sat = -1, signal = -1;  // -1: absent (signal is optional)
  static GnssTruthColumns Of(const CsvTable& t);
  bool ok() const { return week >= 0 && tow >= 0 && sat >= 0; }
};

struct GnssTruthKey {
  GpsTime time;
  SatId sat;
  char band = '1';  // BandOfSignalCode of the signal; '1' without the column or a digit
};

// Row `row` of t; an error naming the file, the line and the field when week or tow is not a
// number, the row is too short or the satellite id is not one.
Result<GnssTruthKey> ReadGnssTruthKey(const CsvTable& t, size_t row, const GnssTruthColumns& c);

}  // namespace canyon
