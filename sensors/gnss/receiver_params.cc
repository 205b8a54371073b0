#include "sensors/gnss/receiver_params.h"

namespace canyon::sensors {

bool ReceiverParams::IsValid(std::string* why) const {
  if (signals.empty()) {
    *why = "no signals configured";
    return false;
  }
  for (const Signal& s : signals) {
    if (!CarrierFrequencyHz(s.system, s.band)) {
      *why = "unknown signal " + std::string(1, SystemLetter(s.system)) + s.Code();
      return false;
    }
  }
  const char* loop_why = nullptr;
  if (!loops.IsValid(&loop_why)) {
    *why = loop_why;
    return false;
  }
  if (antenna.cn0_zenith_dbhz < 10 || antenna.cn0_zenith_dbhz > 70) {
    *why = "cn0_zenith_dbhz must be in [10, 70]";
    return false;
  }
  if (lock.tracking_cn0_dbhz > lock.acquisition_cn0_dbhz ||
      lock.code_tracking_cn0_dbhz > lock.code_acquisition_cn0_dbhz) {
    *why = "tracking threshold above acquisition threshold";
    return false;
  }
  if (lock.code_tracking_cn0_dbhz > lock.tracking_cn0_dbhz) {
    *why = "code tracking threshold above the carrier tracking threshold";
    return false;
  }
  return true;
}

double ChipRateHz(const Signal& s) {
  switch (s.system) {
    case GnssSystem::kBeidou:
      if (s.band == '2' || s.band == '7' || s.band == '6') return s.band == '6' ? 10.23e6 : 2.046e6;
      return 10.23e6;  // B2a, B2b
    case GnssSystem::kGlonass:
      return s.band == '3' ? 10.23e6 : 0.511e6;
    default:
      if (s.band == '5' || s.band == '7' || s.band == '8' || s.band == '6') return 10.23e6;
      return 1.023e6;  // L1 C/A, L2C, E1
  }
}

}  // namespace canyon::sensors
