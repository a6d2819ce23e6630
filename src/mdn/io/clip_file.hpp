// A clip of either kind read from, or written to, a file or memory: the one entry point the C API,
// the Python module and engines use. Public header (include/mdn/mdn.hpp).
//
// Contract. `read_clip` picks the reader by the path as the mdn command does: keypoint files
// (io/keypoint_files.hpp: .npy, .csv, OpenPose folders, .npz holding keypoints) become Keypoints,
// other paths motions (io/motion_file.hpp: .bvh, AMASS .npz). The result keeps what the writer
// needs to write the clip back in its own format with everything the denoiser did not change as
// read. `read_clip_memory` reads a BVH text or a .npy array's bytes. `write_clip` writes by the
// output's extension, atomically; a keypoint clip goes back in the format it was read from
// (`source`), else as a new .npy, .npz or .csv. Every error is an InputError naming the file.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mdn/core/clip.hpp"
#include "mdn/io/keypoint_files.hpp"
#include "mdn/io/motion_file.hpp"

namespace mdn {

struct ClipReadOptions {
  MotionReadOptions motion;
  KeypointReadOptions keypoints;
};

struct ClipFile {
  Clip clip = Clip(Motion());
  /// Keypoints: the file as read (for writing back); null for motions (they keep theirs).
  std::shared_ptr<const KeypointFile> source;
  std::vector<std::string> warnings;
  std::string path;  // the file, or the name given for memory: messages name it
};

ClipFile read_clip(const std::string& path, const ClipReadOptions& options = {});
/// `format`: "bvh" or "npy"; `name` stands for the file in messages.
ClipFile read_clip_memory(std::string_view bytes, const std::string& format, const std::string& name,
                          const ClipReadOptions& options = {});
/// `source`: the file a keypoint clip was read from (null: written as a new file).
void write_clip(const Clip& clip, const std::string& path, const KeypointFile* source = nullptr);

}  // namespace mdn
