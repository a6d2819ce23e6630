// Zero-phase Butterworth low-pass (scipy.signal.butter + filtfilt): a digital Butterworth filter
// of `order` with cutoff `cutoff_hz` (bilinear transform with pre-warping), run forward then
// backward, so the magnitude response is |H|^2 and the phase is zero. Borders as filtfilt's
// defaults: odd extension by 3 * (order + 1) samples and steady-state initial conditions. The DC
// gain is 1: constants pass unchanged; linear ramps pass unchanged away from the ends (the
// initial state assumes a constant, so a ramp's first samples carry a short transient).
#pragma once

#include <vector>

#include "mdn/filters/track.hpp"

namespace mdn {

struct IirCoefficients {
  std::vector<double> b, a;  // a[0] == 1
};

IirCoefficients butterworth_lowpass(int order, double cutoff_hz, double fps);
/// |H(e^{iw})| of the one-way filter at `hz`.
double iir_magnitude(const IirCoefficients& c, double hz, double fps);
Track butterworth_filtfilt(const Track& x, double cutoff_hz, double fps, int order);

}  // namespace mdn
