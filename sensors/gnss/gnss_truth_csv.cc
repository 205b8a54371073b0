#include "sensors/gnss/gnss_truth_csv.h"

#include <cstdio>
#include <fstream>

namespace canyon::sensors {

std::string GnssTruthCsvHeader() {
  return "week,tow,sat,signal,class,excess_delay_m,code_mp_m,phase_mp_m,cn0_dbhz,el_deg,az_deg,"
         "ambiguity,slip,tracked,carrier\n";
}

void AppendGnssTruthCsv(const std::vector<GnssTruthRow>& rows, std::string* out) {
  char buf[256];
  for (const auto& r : rows) {
    const int n = std::snprintf(
        buf, sizeof(buf), "%d,%.3f,%s,%s,%s,%.4f,%.4f,%.4f,%.2f,%.3f,%.3f,%lld,%d,%d,%d\n",
        r.time.week(), r.time.tow_s(), r.sat.ToString().c_str(), r.signal.Code().c_str(),
        SignalClassName(r.signal_class), r.excess_delay_m, r.code_mp_m, r.phase_mp_m,
        r.cn0_dbhz, r.el_deg, r.az_deg, static_cast<long long>(r.ambiguity), r.slip ? 1 : 0,
        r.tracked ? 1 : 0, r.carrier ? 1 : 0);
    out->append(buf, static_cast<size_t>(n));
  }
}

Status WriteGnssTruthCsv(const std::string& path, const std::vector<GnssTruthRow>& rows) {
  std::string text = GnssTruthCsvHeader();
  text.reserve(rows.size() * 90);
  AppendGnssTruthCsv(rows, &text);
  std::ofstream out(path, std::ios::binary);
  if (!out) return Failure("cannot write " + path);
  out << text;
  if (!out) return Failure("write failed: " + path);
  return Status::Ok();
}

}  // namespace canyon::sensors
