#include "mdn/io/clip_file.hpp"

#include "mdn/io/bvh.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

namespace {

ClipFile from_keypoint_file(KeypointFile kf) {
  ClipFile out;
  out.path = kf.path;
  out.clip = Clip(kf.clip);
  out.warnings = kf.warnings;
  out.source = std::make_shared<const KeypointFile>(std::move(kf));
  return out;
}

}  // namespace

ClipFile read_clip(const std::string& path, const ClipReadOptions& options) {
  if (is_keypoint_path(path)) {
    KeypointReadOptions o = options.keypoints;
    o.limits = options.motion.limits;
    return from_keypoint_file(read_keypoints(path, o));
  }
  ClipFile out;
  out.path = path;
  out.clip = Clip(read_motion(path, options.motion, &out.warnings));
  return out;
}

ClipFile read_clip_memory(std::string_view bytes, const std::string& format, const std::string& name, const ClipReadOptions& options) {
  if (format == "npy") {
    KeypointReadOptions o = options.keypoints;
    o.limits = options.motion.limits;
    return from_keypoint_file(parse_keypoint_npy(bytes, name, o));
  }
  if (format != "bvh") throw InputError(name, "reads from memory take \"bvh\" or \"npy\", not \"" + format + "\"");
  if (bytes.size() > options.motion.limits.max_file_bytes) throw InputError(name, "larger than the limit of " + std::to_string(options.motion.limits.max_file_bytes) + " bytes");
  BvhReadOptions o;
  o.keep_text = options.motion.keep_text;
  o.allow_nonfinite = options.motion.allow_nonfinite;
  o.unit_mm = options.motion.unit_mm;
  o.limits = options.motion.limits;
  ClipFile out;
  out.path = name;
  out.clip = Clip(parse_bvh(bytes, name, o, &out.warnings));
  return out;
}

void write_clip(const Clip& clip, const std::string& path, const KeypointFile* source) {
  if (clip.kind() == ClipKind::Rotations) {
    write_motion(clip.motion(), path);
    return;
  }
  if (source) {
    write_keypoints(clip.keypoints(), *source, path);
    return;
  }
  const KeypointFormat format = keypoint_format_of(path);
  if (format == KeypointFormat::OpenPose) throw InputError(path, "OpenPose folders are written only from OpenPose input");
  const KeypointFile like = keypoint_file_of(clip.keypoints(), format);
  write_keypoints(clip.keypoints(), like, path);
}

}  // namespace mdn
