// Keypoint tracks as pose estimators write them: .npy, .npz (a named member), OpenPose's folder
// of per-frame JSON, CSV. Read into Keypoints (core/keypoints.hpp); written back in the input's
// format (or another, by the output's name) with everything the denoiser did not change as read.
//
// Contract. Formats, by the path: a folder (an existing one, a path ending in "/" or a name
// without extension) is OpenPose JSON, one file
// per frame in name order, `people[i].pose_keypoints_2d` flat x, y, c; ".npy" an array (frames,
// points, d); ".npz" the member `key`, else the first of keypoints3d, keypoints2d, keypoints,
// joints3d, joints2d, kps, poses_3d, positions; ".csv" a header row then one row per frame, the
// columns NAME_x, NAME_y, [NAME_z], [NAME_c] per point (an optional leading frame or time
// column). For arrays, d is 2 (x, y), 4 (x, y, z, confidence: mmhuman3d's keypoints3d) or 3: 3D,
// unless `dims` is 2 or the member's name ends in "2d" (x, y, confidence: keypoints2d). A point
// is missing (NaN) where a coordinate is NaN or its confidence is 0, and in OpenPose where a
// coordinate is exactly 0 (its mark for "not detected", written at times with a confidence above
// 0); its values as read are kept and written back unchanged.
//
// OpenPose people: the followed person is, on the first frame with anyone, the one with the
// highest summed confidence; on each later frame, the person nearest to the followed person's
// last seen keypoints (mean distance over the points seen in both: confidence above 0, no
// coordinate 0), unless that distance exceeds the larger side of the box around those last seen
// keypoints, when the frame counts as missing; a frame with nobody is missing. Other people are
// written back untouched.
//
// The layout: `layout` by name (core/keypoint_layouts.hpp), else the named layout with the file's
// point count when exactly one has it, else (none has it) "custom" with points p0, p1, ...;
// OpenPose's 25 points must be named (body_25 or body_25b). The rate: `fps`, else the file's
// (an npz member fps or mocap_framerate), else 30 with a warning. Every error is an InputError
// naming the file (and the frame file or CSV line).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mdn/core/keypoints.hpp"
#include "mdn/io/limits.hpp"
#include "mdn/io/npy.hpp"

namespace mdn {

enum class KeypointFormat { Npy, Npz, OpenPose, Csv };

struct KeypointReadOptions {
  std::string layout;
  std::string key;
  int dims = 0;      // 0: from the array (see above)
  double fps = 0;    // 0: the file's, else 30
  ReadLimits limits;
};

/// A keypoint clip with what its file held, for writing back.
struct KeypointFile {
  Keypoints clip;
  KeypointFormat format = KeypointFormat::Npy;
  std::string path, key;
  bool confidence_column = false;       // arrays and CSV: the file had one
  std::vector<double> raw;              // arrays and CSV: the values as read, frames x points x d
  int raw_d = 0;
  Npz npz;                              // npz: every member as read (the others are kept on writing)
  std::vector<std::string> frame_files, frame_texts;  // OpenPose: per frame, its file name and text
  std::vector<int> person;              // OpenPose: the followed person per frame, -1 none
  std::vector<std::string> csv_header;
  std::vector<std::string> warnings;
};

/// The layout named `name` (core/keypoint_layouts.hpp), or an InputError naming `file` that lists
/// the known names.
std::shared_ptr<const KeypointLayout> layout_named(const std::string& name, int dims, const std::string& file);
/// The layout of a clip of `points` points: the one named (InputError naming `file` for an unknown
/// name or another point count), else the named layout with that many points when exactly one has
/// it, else (none has it) "custom" with points p0, p1, ...
std::shared_ptr<const KeypointLayout> resolve_layout(const std::string& name, int points, int dims, const std::string& file);
/// Whether the path names a keypoint file (by the rules above; .npz: holds no AMASS "poses").
bool is_keypoint_path(const std::string& path);
KeypointFormat keypoint_format_of(const std::string& path);
KeypointFile read_keypoints(const std::string& path, const KeypointReadOptions& options = {});
/// A .npy array held in memory, read as `read_keypoints` reads a .npy file; `name` stands for the
/// file in messages.
KeypointFile parse_keypoint_npy(std::string_view bytes, const std::string& name, const KeypointReadOptions& options = {});
/// What `write_keypoints` needs to write a clip that was not read from a file (.npy, .npz, .csv):
/// its points as they are, with a confidence column where the clip has confidences.
KeypointFile keypoint_file_of(const Keypoints& clip, KeypointFormat format);
/// Writes `clip` (the points and frames of `like.clip`) to `path` atomically, in the format of
/// the path; in `like`'s own format, everything but the followed points' coordinates is written
/// as `like` read it. A point missing in `clip` but not in `like` is written missing: NaN (0 in
/// OpenPose) with confidence 0; a point missing in `like` but not in `clip` (a filled estimate) is
/// written with its coordinates and the confidence as read.
void write_keypoints(const Keypoints& clip, const KeypointFile& like, const std::string& path);

}  // namespace mdn
