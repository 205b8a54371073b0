// Per-signal sigmas of the 3DLA GNSS factors (the paper's eq. 2 text; tdla_options.h).
//
//   sigma_code^2   = sigma0^2 q(C/N0, el) per receiver (estimator/spp/code_weighting.h, the
//                    paper's ref. [41]); the SD variance is rover + base, the DD factor's
//                    variance var_SD(s) + var_SD(w) (each DD factor is weighted on its own, as
//                    the paper's eq. 2; the correlation through the master is not modelled).
//   sigma_phase    = sigma_code / ratio         (m; ratio 500, the paper 100: tdla_options.h)
//   sigma_Doppler  = 0.1 sigma_code             (m/s on the range rate; undifferenced, rover;
//                                                the paper sigma_code)
//   sigma_N        = sigma_phase / wavelength   (cycles: sigma_N = sigma_phase in metres)
#pragma once

#include "estimator/tdla/tdla_options.h"

namespace canyon::tdla {

struct ReceiverSignal {
  double elevation_rad = 0.0;
  double cn0_dbhz = 0.0;  // NaN: the weighting's cn0_when_missing_dbhz
};

// Single-difference code variance (m^2): rover + base (or the rover alone when
// single_difference_doubles is false).
double SdCodeVarianceM2(const TdlaWeightOptions& o, const ReceiverSignal& rover,
                        const ReceiverSignal& base);

struct DdSigmas {
  double code_m = 0.0;
  double phase_m = 0.0;
  double ambiguity_cycles = 0.0;
};

// Sigmas of the DD factors of satellite s against master w (SD code variances in m^2).
DdSigmas DdFactorSigmas(const TdlaWeightOptions& o, double sd_code_var_s_m2,
                        double sd_code_var_w_m2, double wavelength_m);

// Sigma of an undifferenced Doppler factor (m/s), from the rover's signal.
double DopplerSigmaMps(const TdlaWeightOptions& o, const ReceiverSignal& rover);

}  // namespace canyon::tdla
