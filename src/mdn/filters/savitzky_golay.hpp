// Savitzky-Golay smoothing (scipy.signal.savgol_filter, mode "interp"): in the interior, the
// value at the centre of a least-squares polynomial of degree `order` fitted to `window` frames
// (odd); within window/2 of either end, the polynomial fitted to the first (last) window,
// evaluated there. Polynomials of degree <= order pass unchanged everywhere. A track shorter than
// the window is fitted whole with a polynomial of degree min(order, frames - 1).
#pragma once

#include "mdn/filters/track.hpp"

namespace mdn {

Track savitzky_golay(const Track& x, int window, int order);

}  // namespace mdn
