// DATASET/truth/gnss.csv and truth/gnss_base.csv: one row per satellite and signal above the
// horizon per epoch, with a header row. Columns (docs/dataset.md):
//   week, tow (epoch tag, GPST s), sat (G05), signal (RINEX code 1C), class (los | multipath |
//   nlos | foliage | blocked), excess_delay_m, code_mp_m, phase_mp_m, cn0_dbhz, el_deg, az_deg,
//   ambiguity (true integer of this receiver's current lock, cycles), slip (0/1: a cycle slip
//   happened since the previous epoch), tracked (0/1: the receiver
//   outputs the signal, i.e. its code loop tracks), carrier (0/1: carrier phase output too).
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "sensors/gnss/gnss_receiver_sim.h"

namespace canyon::sensors {

std::string GnssTruthCsvHeader();
void AppendGnssTruthCsv(const std::vector<GnssTruthRow>& rows, std::string* out);
Status WriteGnssTruthCsv(const std::string& path, const std::vector<GnssTruthRow>& rows);

}  // namespace canyon::sensors
