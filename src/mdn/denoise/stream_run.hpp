// A method run the way live input reaches it: one frame per push, so that the estimate of frame t
// can use the frames up to t + lookahead only (no later frame has been pushed). The streaming
// evaluation (`mdn eval --streaming`) runs every method this way.
// Public header (include/mdn/mdn.hpp).
//
// Contract. The method must stream (requirements().lookahead >= 0; else InputError naming
// `info.name`). After the push of frame t, exactly max(0, t + 1 - lookahead) frames must have
// been handed out, and after the flushes every frame: a stream that holds a frame back longer
// than it declares (so that its estimate could draw on later frames) is an InputError naming the
// method, the frame and its declared lookahead. An offline `run` of the method is never used.
#pragma once

#include <string>

#include "mdn/denoise/method.hpp"

namespace mdn {

/// The loop both use (and Method's default offline run): every frame of `in` pushed, then the
/// flushes, each estimate written to `out`, the stream held to its own lookahead as above.
void push_frames(Stream& stream, const std::string& method, const TrackView& in, TrackSpan out, const std::string& name);

Track run_as_stream(const Method& method, const TrackView& in, const TrackInfo& info);

}  // namespace mdn
