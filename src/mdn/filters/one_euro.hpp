// The One-Euro filter (Casiez, Roussel, Vogel, CHI 2012): an adaptive first-order low-pass whose
// cutoff rises with speed, fc = min_cutoff + beta * |dx/dt|, the derivative itself low-passed at
// d_cutoff. Time is in seconds (1 / fps per frame), cutoffs in Hz. Causal, one pass, per channel.
#pragma once

#include "mdn/filters/track.hpp"

namespace mdn {

Track one_euro_filter(const Track& x, double fps, double min_cutoff, double beta, double d_cutoff = 1.0);

}  // namespace mdn
