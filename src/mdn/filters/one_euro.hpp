// The One-Euro filter (Casiez, Roussel, Vogel, CHI 2012): an adaptive first-order low-pass whose
// cutoff rises with speed, fc = min_cutoff + beta * |dx/dt|, the derivative itself low-passed at
// d_cutoff. Time is in seconds (1 / fps per frame), cutoffs in Hz. Causal, one pass, per channel.
//
// `OneEuroState` is the filter as a stream: push one frame of every channel, get that frame's
// estimate at once (no lookahead). A missing value (NaN) yields the channel's last estimate and
// leaves its state alone; the next value seen is filtered over the whole time elapsed since the
// last one (One-Euro's own timestamps). A channel that has seen no value yet gives NaN. The
// offline `one_euro_filter` is this state run over the track, so both give identical numbers.
#pragma once

#include <vector>

#include "mdn/filters/track.hpp"

namespace mdn {

class OneEuroState {
 public:
  OneEuroState(int channels, double fps, double min_cutoff, double beta, double d_cutoff = 1.0);
  int channels() const { return static_cast<int>(prev_.size()); }
  /// x and y hold `channels()` values; y may be x.
  void push(const double* x, double* y);
  void reset();

 private:
  double te_, min_cutoff_, beta_, d_cutoff_, ad_;
  std::vector<double> prev_, dprev_;
  std::vector<int> elapsed_;  // frames since the last value seen; 0: none seen yet
};

Track one_euro_filter(const Track& x, double fps, double min_cutoff, double beta, double d_cutoff = 1.0);

}  // namespace mdn
