// The clip driver: a method applied to a clip as a user hands it over. Public header
// (include/mdn/mdn.hpp).
//
// Contract. The method's requirements are checked against the clip's description first
// (InputError naming the clip, nothing computed). Then, for rotations on a skeleton:
//  - the joints: those given by name, else the method's own (a learned model's, in its order),
//    else the non-root joints with three rotation channels that move (data/pose_vector.hpp);
//  - their rotations become the body-pose track (continuous axis-angle) the method denoises;
//    unless `keep_root` or the method takes only body poses, the root's (the motion root of
//    core/motion_analysis.hpp: Bandai's Hips below its static joint_Root) translation (per axis,
//    where the root has position channels) and orientation (a sign-aligned quaternion track,
//    re-normalised) go through the method too. Every other channel is passed through untouched;
//  - the cgspeed reference T-pose frame, when present (io/reference_pose.hpp), is left exactly as
//    it is and kept out of the filtering;
//  - a method that runs at another frame rate gets a resampled copy whose result is resampled
//    back to the clip's own frames; on a clip 1.5 times its rate or faster, round(ratio) copies
//    that start at evenly spaced phases (120 -> 30 fps: frames p, p + 4, ..., p = 0..3), so that
//    no input frame goes unread, their results averaged on each frame they span.
// For keypoints, every coordinate of every point is one channel of the track (methods with
// `any_channels`); confidences are passed through. Missing points (NaN) are filled by linear
// interpolation between the frames where the point is seen for the method and are missing again
// in the result unless `fill_missing`.
// With `keep_contacts`, a skeleton without legs is an InputError naming the clip; 3D keypoints of a
// layout with legs are pinned too (feet/keep_contacts.hpp, the track's unit from its legs' length),
// 2D keypoints and a layout without legs are InputErrors.
// `fill_nonfinite` interpolates NaN/inf frames of a motion (readers refuse them otherwise).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mdn/core/clip.hpp"
#include "mdn/core/rotation.hpp"
#include "mdn/denoise/method.hpp"

namespace mdn {

struct KeepContactsReport;

struct ClipDenoiseOptions {
  bool keep_root = false;
  /// After denoising, pin the feet where they touch the ground (feet/keep_contacts.hpp), on the
  /// contacts detected on the input clip (feet/contacts.hpp); `feet` names the ankles where the
  /// names and the tree do not find them (feet/foot_rig.hpp).
  bool keep_contacts = false;
  std::vector<std::string> feet;
  /// With keep_contacts, where given: what the pins did (feet/keep_contacts.hpp).
  KeepContactsReport* contacts_report = nullptr;
  /// Keypoints: the result holds the method's estimate at missing points too (their confidence
  /// stays as given) instead of leaving them missing.
  bool fill_missing = false;
  /// The joints were chosen because they move (`select_joints` with no names, for a method that
  /// names none; see `joints_chosen_by_motion`). A streaming method then writes each joint as read
  /// until `lookahead` frames before it first moves, as its stream must, not knowing the future
  /// (denoise/motion_stream.hpp): a file denoised offline and the same file streamed are the same
  /// bytes, learned models (which see every joint given) included. The Clip overload of
  /// `denoise_clip` sets it itself.
  bool joints_by_motion = false;
};

/// The joints `method` denoises in `clip`: `names` when given, else the method's, else the
/// clip's moving joints (for a streaming method every candidate, each then written as read until
/// it moves: see joints_by_motion). InputError naming `clip_name` and the first joint that is
/// missing or has no three rotation channels, or when nothing moves.
std::vector<int> select_joints(const Method& method, const Motion& clip, const std::vector<std::string>& names, const std::string& clip_name);

/// Whether `select_joints` chooses the joints of `clip` by whether they move: no names given, the
/// method names none, and the skeleton's candidates need motion (data/pose_vector.hpp).
bool joints_chosen_by_motion(const Method& method, const Motion& clip, const std::vector<std::string>& names);

/// The motion with `joints` denoised (and the root, see above), at the motion's own rate, every
/// frame included: the step below the clip driver.
Motion denoise_motion(const Method& method, const Motion& noisy, const std::vector<int>& joints, const ClipDenoiseOptions& options = {},
                      const std::string& clip_name = "clip");

Motion denoise_clip(const Method& method, const Motion& clip, const std::vector<int>& joints, const ClipDenoiseOptions& options = {},
                    const std::string& clip_name = "clip");
/// Either kind; rotations on the joints of `select_joints(method, clip, joint_names, ...)`.
Clip denoise_clip(const Method& method, const Clip& clip, const std::vector<std::string>& joint_names = {},
                  const ClipDenoiseOptions& options = {}, const std::string& clip_name = "clip");

/// The keypoint path of `denoise_clip` on a caller's row-major arrays, frames x points x dims of
/// `layout` (NaN: a missing point), written to `out` (same shape, distinct memory). Without
/// missing points the method reads `in` in place. InputError naming `name` for a method that
/// cannot serve the layout or the rate. The float overload converts the input once (engines and
/// pose estimators hold float32); the result is in doubles either way, as mdn computes.
void denoise_keypoint_array(const Method& method, const double* in, double* out, int frames,
                            const std::shared_ptr<const KeypointLayout>& layout, double fps, bool fill_missing = false,
                            const std::string& name = "keypoints");
void denoise_keypoint_array(const Method& method, const float* in, double* out, int frames,
                            const std::shared_ptr<const KeypointLayout>& layout, double fps, bool fill_missing = false,
                            const std::string& name = "keypoints");
/// The same with the clip driver's options (`fill_missing`, `keep_contacts` on 3D points): what
/// `denoise_clip` gives for a clip of these points.
void denoise_keypoint_array(const Method& method, const double* in, double* out, int frames,
                            const std::shared_ptr<const KeypointLayout>& layout, double fps, const ClipDenoiseOptions& options,
                            const std::string& name = "keypoints");
/// Rotations and translations that are not finite are replaced by interpolation (slerp / linear)
/// between the nearest finite frames of the same joint, or held at the edges. InputError
/// (naming `name` and the joint) when a joint has no finite frame at all.
Motion fill_nonfinite(const Motion& m, const std::string& name);
/// Frames with any non-finite rotation or translation.
std::vector<int> nonfinite_frames(const Motion& m);

}  // namespace mdn
