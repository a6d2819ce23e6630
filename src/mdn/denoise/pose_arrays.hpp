// A caller's poses as plain arrays (an engine's skeleton, the C API, Python): every joint of a
// skeleton, in its joint order, a local rotation (w, x, y, z) and, where the caller has them, a
// local translation (file units, as Clip.translations gives them: the root's position in the
// world, the other joints' offsets). Public header (include/mdn/mdn.hpp).
//
// Contract. `read_pose` sets frame f of a motion from J x 4 rotation values and, unless
// `translations` is null, J x 3 translation values (null: the joints keep the motion's
// translations, the rest offsets of a new motion). A quaternion that is zero or not finite, or a
// translation that is not finite, is an InputError naming `name`, the frame (`frame`) and the joint;
// quaternions are normalised. `write_pose` is its inverse (translations skipped when null).
// `denoise_pose_arrays` denoises such arrays, frames x J, as `denoise_clip` denoises a clip of the
// same poses (denoise/clip_denoise.hpp): the body joints of `joint_names` (else the method's or
// the moving ones), the root's orientation and, unless `keep_root`, its translation (meaningful
// where translations are given), the feet pinned with `keep_contacts`.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/denoise/method.hpp"

namespace mdn {

void read_pose(Motion& m, int f, const double* rotations, const double* translations, const std::string& name, long frame);
void write_pose(const Motion& m, int f, double* rotations, double* translations);

/// The motion of frames x J arrays (`translations` may be null), checked as `read_pose` checks.
Motion motion_of_pose_arrays(const std::shared_ptr<const Skeleton>& skeleton, const double* rotations, const double* translations,
                             int frames, double fps, const std::string& name);

/// The denoised motion; its frames hold the result (write_pose reads them out).
Motion denoise_pose_arrays(const Method& method, const std::shared_ptr<const Skeleton>& skeleton, const double* rotations,
                           const double* translations, int frames, double fps, const ClipDenoiseOptions& options = {},
                           const std::vector<std::string>& joint_names = {}, const std::string& name = "rotations");

}  // namespace mdn
