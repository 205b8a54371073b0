// What the RTK filter gives per epoch: the antenna position with its quality, and a record per
// satellite (for OUT/satellites.csv; docs/rtk.md describes the columns).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/gnss_time.h"
#include "core/sat_id.h"

namespace canyon {

enum class RtkQuality : int { kNone = 0, kFix = 1, kFloat = 2, kDgps = 4, kSingle = 5 };

struct RtkSatRecord {
  SatId sat;
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;   // at the rover
  bool used = false;            // in a DD code or carrier row of the final update
  bool nlos_flag = false;       // excluded as NLOS by the method (never by conventional RTK)
  // Per frequency slot: the master of this satellite's DD carrier, and the fixed DD integer
  // (N^s - N^master, cycles) when the epoch is fixed. The master's own record names itself.
  std::array<std::optional<SatId>, 2> master;
  std::array<std::optional<int64_t>, 2> fixed_ambiguity;
  std::array<std::string, 2> signal;  // RINEX code of the carrier per slot ("1C", "2W")
};

struct RtkEpochSolution {
  // Solution time: the rover's epoch tag minus its receiver clock offset (as RTKLIB's
  // sol.time), i.e. the GPST of reception. `epoch_time` is the tag itself.
  GpsTime time;
  GpsTime epoch_time;
  double receiver_clock_s = 0.0;
  RtkQuality quality = RtkQuality::kNone;
  Eigen::Vector3d p_ecef_m = Eigen::Vector3d::Zero();  // antenna (ARP), ECEF
  Eigen::Matrix3d cov_ecef_m2 = Eigen::Matrix3d::Zero();
  int num_sats = 0;       // satellites with a valid first-frequency carrier DD
  double age_s = 0.0;     // rover minus base epoch time
  double ratio = 0.0;     // of the last AR attempt (0 when none)
  double adop_cycles = 0.0;
  double success_rate_bootstrap = 0.0;
  int num_fixed_ambiguities = 0;
  int slips = 0;          // slips detected this epoch (LLI + geometry-free + Doppler)
  int code_excluded = 0;  // satellites excluded by the code FDE (sd_code_fde.h)
  std::vector<RtkSatRecord> sats;
};

}  // namespace canyon
