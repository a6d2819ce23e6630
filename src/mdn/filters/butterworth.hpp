// Zero-phase Butterworth low-pass (scipy.signal.butter + filtfilt): a digital Butterworth filter
// of `order` with cutoff `cutoff_hz` (bilinear transform with pre-warping), run forward then
// backward, so the magnitude response is |H|^2 and the phase is zero. Borders as filtfilt's
// defaults: odd extension by 3 * (order + 1) samples and steady-state initial conditions. The DC
// gain is 1: constants pass unchanged; linear ramps pass unchanged away from the ends (the
// initial state assumes a constant, so a ramp's first samples carry a short transient). The
// one-way filter also runs as a stream (`IirStreamState`).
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
/// scipy.signal.lfilter_zi: the state (transposed direct form II) of the filter after a unit
/// step forever.
std::vector<double> iir_steady_state(const IirCoefficients& c);

/// The one-way filter as a stream (causal, no lookahead): each channel starts as if it had seen
/// its first value forever (a constant passes unchanged); a missing value (NaN) is taken as the
/// channel's last value seen; a channel that has seen none gives NaN.
class IirStreamState {
 public:
  IirStreamState(int channels, IirCoefficients c);
  int channels() const { return static_cast<int>(z_.size()); }
  int lookahead() const { return 0; }
  bool push(const double* x, double* y);
  bool flush(double*) { return false; }
  void reset();

 private:
  IirCoefficients c_;
  std::vector<double> zi_;
  std::vector<std::vector<double>> z_;
  std::vector<double> last_;
};

}  // namespace mdn
