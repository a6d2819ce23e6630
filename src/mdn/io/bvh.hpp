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

#include <istream>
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
/// The header `format_bvh` writes (HIERARCHY to "Frame Time:") with a frame count of `frames`.
std::string format_bvh_header(const Motion& motion, long frames);

/// The motion lines `format_bvh` writes, one frame at a time (a line reads its frame and the line
/// before it only), so that a stream writes byte for byte what `format_bvh` writes.
class BvhLineWriter {
 public:
  explicit BvhLineWriter(const Skeleton& skeleton);
  /// Frame f of `m` (of the skeleton given), without the line end.
  std::string line(const Motion& m, int f);

 private:
  std::vector<int> order_;
  std::vector<double> prev_row_;
};

/// A BVH read as it arrives: the header first, then one motion line at a time, so that frames
/// can be cleaned before the input ends. Errors are InputError "name:line: ..." as `parse_bvh`'s.
class BvhStreamReader {
 public:
  /// Reads the header (up to and including "Frame Time:") from `in`, whose first line is line
  /// `lines_before` + 1 of the input (for messages).
  BvhStreamReader(std::istream& in, std::string name, const BvhReadOptions& options = {}, long lines_before = 0);
  /// No frames; the skeleton, the rate, and a source with the file's frame time.
  const Motion& header() const { return header_; }
  long declared_frames() const { return declared_; }
  /// The next motion line (blank lines skipped) as a one-frame motion whose source holds that
  /// line's values and text; false at the end of the input.
  bool next(Motion& frame);
  /// The line last read (1-based).
  long line() const { return line_; }

 private:
  std::istream& in_;
  std::string name_;
  BvhReadOptions options_;
  Motion header_;
  long declared_ = 0, line_ = 0, frames_ = 0;
};

/// Writes atomically (temporary file, then rename).
void write_bvh(const Motion& motion, const std::string& path);

/// Local rotation and translation of joint j from one frame's channel values (degrees, file units).
void joint_pose_from_channels(const Skeleton& skeleton, int j, const double* frame_values, Quat& rotation,
                              Vec3& translation);

}  // namespace mdn
