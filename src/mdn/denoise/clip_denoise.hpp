// Denoising a whole clip as a user hands it over: the cgspeed reference T-pose frame (when
// present) is left exactly as it is and kept out of the filtering; a method that needs another
// frame rate runs on a resampled copy whose result is resampled back to the clip's own frames;
// NaN/inf frames are either refused by the reader or, with `fill_nonfinite`, interpolated first.
#pragma once

#include <string>
#include <vector>

#include "mdn/denoise/denoiser.hpp"

namespace mdn {

struct ClipDenoiseOptions {
  bool keep_root = false;
};

Motion denoise_clip(Denoiser& method, const Motion& clip, const std::vector<int>& joints, const ClipDenoiseOptions& options = {});

/// Rotations and translations that are not finite are replaced by interpolation (slerp / linear)
/// between the nearest finite frames of the same joint, or held at the edges. InputError
/// (naming `name` and the joint) when a joint has no finite frame at all.
Motion fill_nonfinite(const Motion& m, const std::string& name);
/// Frames with any non-finite rotation or translation.
std::vector<int> nonfinite_frames(const Motion& m);

}  // namespace mdn
