#include "core/evaluation/gnss_truth_key.h"

#include "core/evaluation/ambiguity_truth.h"

namespace canyon {

GnssTruthColumns GnssTruthColumns::Of(const CsvTable& t) {
  return {t.Column("week"), t.Column("tow"), t.Column("sat"), t.Column("signal")};
}

Result<GnssTruthKey> ReadGnssTruthKey(const CsvTable& t, size_t i, const GnssTruthColumns& c) {
  auto week = t.Integer(i, c.week);
  if (!week.ok()) return week.error();
  auto tow = t.Number(i, c.tow);
  if (!tow.ok()) return tow.error();
  const auto& row = t.rows()[i];
  if (c.sat >= static_cast<int>(row.size())) return BadInput("row too short", t.name(), t.LineOf(i));
  auto sat = SatId::Parse(row[c.sat]);
  if (!sat) return BadInput("bad satellite id '" + row[c.sat] + "'", t.name(), t.LineOf(i), "sat");
  GnssTruthKey k;
  k.time = GpsTime::FromWeekTow(static_cast<int>(*week), *tow);
  k.sat = *sat;
  if (c.signal >= 0 && c.signal < static_cast<int>(row.size())) {
    const char b = BandOfSignalCode(row[c.signal]);
    if (b != 0) k.band = b;
  }
  return k;
}

}  // namespace canyon
