// BVH reader and writer.
//
// Contract. Any channel order, position and rotation channels on any joint, End Sites or none,
// LF/CRLF/mixed line endings, tabs, scientific notation. Angles are degrees in the file and
// radians (as quaternions) in the Motion; lengths stay in file units (`unit_mm` is guessed from
// the rest height unless given). A joint's rotation is the product of its rotation channels in
// the order listed; position channels replace the matching offset components for that frame.
// The reader keeps the channel values (and, with `keep_text`, their original text) as the
// Motion's source, so that `write_bvh` writes untouched channels back exactly as read.
// Errors are InputError "file:line: ...". More motion lines than `Frames:` declares are read up to
// the declared count, with a warning; fewer is an error.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/io/limits.hpp"

namespace mdn {

/// What the BVH reader keeps of a file besides its channel values: the original text of every
/// value (with `keep_text`), for byte-exact write-back, and the "Frame Time:" value as written.
struct BvhSource : ClipSource {
  std::string text;
  std::vector<uint32_t> token_start;  // per value, row-major like `values`
  std::vector<uint16_t> token_length;
  std::string frame_time_text;
  bool has_text() const { return !token_start.empty(); }
};

struct BvhReadOptions {
  bool keep_text = true;         // keep the original text of every value
  bool allow_nonfinite = false;  // keep NaN/inf values (for --fill); otherwise an error
  double unit_mm = -1.0;         // millimetres per file unit; < 0: guess from the rest height
  ReadLimits limits;
};

Motion read_bvh(const std::string& path, const BvhReadOptions& options = {},
                std::vector<std::string>* warnings = nullptr);
/// Parses BVH text; `name` is used in error messages.
Motion parse_bvh(std::string_view text, const std::string& name, const BvhReadOptions& options = {},
                 std::vector<std::string>* warnings = nullptr);

/// The BVH text of a motion (LF line endings, tab indentation, shortest round-trip numbers).
std::string format_bvh(const Motion& motion);
/// Writes atomically (temporary file, then rename).
void write_bvh(const Motion& motion, const std::string& path);

/// Local rotation and translation of joint j from one frame's channel values (degrees, file units).
void joint_pose_from_channels(const Skeleton& skeleton, int j, const double* frame_values, Quat& rotation,
                              Vec3& translation);

}  // namespace mdn
