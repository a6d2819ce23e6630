// Whole clips of any length through a method that works on windows of T frames: windows start
// every T - overlap frames (the last one flush with the end), each is denoised on its own, and
// overlapping parts are cross-faded with raised-cosine weights that sum to one, so that no seam
// shows. A clip shorter than T is extended to T frames by half-sample reflection at its end,
// denoised, and cut back.
#pragma once

#include <functional>
#include <vector>

#include "mdn/filters/track.hpp"

namespace mdn {

using WindowFunction = std::function<Track(const Track&)>;
/// Runs `f` on every window at once (a batch), for methods that are faster batched.
using BatchWindowFunction = std::function<std::vector<Track>(const std::vector<Track>&)>;

std::vector<int> window_starts(int frames, int T, int overlap);
Track denoise_windowed(const Track& x, int T, int overlap, const BatchWindowFunction& f);
Track denoise_windowed(const Track& x, int T, int overlap, const WindowFunction& f);

}  // namespace mdn
