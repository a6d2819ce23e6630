// Savitzky-Golay with a lookahead, as a stream: the estimate of frame t is the least-squares
// polynomial of degree `order` through the `window` frames that end at frame t + lookahead,
// evaluated at frame t, so it reads no frame after t + lookahead (lookahead 0: causal; lookahead
// (window - 1) / 2: the centred filter of filters/savitzky_golay.hpp away from the ends).
//
// Contract. Near the start, and for the last `lookahead` frames (`flush`), the window is the
// frames that exist in that span. Missing values (NaN) are left out of the fit; the degree is
// min(order, values in the window - 1); a window with no value gives NaN. State is the last
// `window` frames. The offline run is this stream over the track.
#pragma once

#include <vector>

namespace mdn {

class CausalSavgolState {
 public:
  CausalSavgolState(int channels, int window, int order, int lookahead);
  int channels() const { return channels_; }
  int lookahead() const { return lookahead_; }
  bool push(const double* x, double* y);
  bool flush(double* y);
  void reset();

 private:
  void estimate(long t, long last, double* y) const;
  int channels_, window_, order_, lookahead_;
  std::vector<double> ring_;     // window_ frames x channels_
  std::vector<double> weights_;  // the fit's value at t as a weighted sum of a full window
  long pushed_ = 0, handed_ = 0;
};

}  // namespace mdn
