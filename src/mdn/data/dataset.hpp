// Dataset: the clips of a folder, split by subject (or style), prepared as the models see them.
//
// Contract. `scan_clips` finds .bvh and .npz files under a folder (recursively, sorted by path).
// A clip's group is what the split goes by: for a Bandai Namco file name
// "dataset-N_{content}_{style}_{id}" its style; otherwise its subject, the part of its file name
// before the first '_' (CMU: "02_01.bvh" -> "02"), or its parent folder's name when the name has
// no '_'. The rules of PROTOCOL.md: a folder whose clips are all Bandai files is split by style
// (test angry old proud, validation happy tired, train the rest); otherwise by CMU subject (train
// 01 05 06 13 14, validation 07, test 02 08). A folder none of whose groups a rule names (the
// user's own data) is split by group, deterministically: the groups sorted by name, every 10th to
// validation and every 10th + 1 to test, or, with fewer than three groups, by clip in the same
// pattern. A spec given by the caller replaces the folder's rule.
// Prepared clips have cgspeed's reference T-pose frame and the converter's blend from it into the
// take dropped (io/reference_pose.hpp: frames_before_take, 9 frames at 120 fps; the 30 fps frames
// kept are still raw frames 1 + 4k, PROTOCOL.md's grid, from raw frame 9 on) and are
// resampled to `fps` (30: every 4th frame of a 120 fps clip, exactly; a clip already at that rate,
// as core/clip_description.hpp's same_fps reads it, is kept as it is).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mdn/core/motion.hpp"
#include "mdn/data/pose_vector.hpp"

namespace mdn {

enum class Split { Train, Validation, Test };
std::string split_name(Split s);

struct SplitSpec {
  std::vector<std::string> train{"01", "05", "06", "13", "14"};
  std::vector<std::string> validation{"07"};
  std::vector<std::string> test{"02", "08"};
};
/// PROTOCOL.md's split of the Bandai Namco dataset, by style.
SplitSpec bandai_split();

struct ClipRef {
  std::string path;
  std::string subject;  // the split group: subject, or style for Bandai files
  Split split = Split::Train;
};

/// The style of a Bandai Namco file name ("dataset-1_walk_angry_001.bvh" -> "angry"), or "".
std::string bandai_style(const std::string& path);
/// The clip's split group (see above).
std::string subject_of(const std::string& path);
/// With no `spec`, the folder's own rule (see above). InputError when the folder is missing or holds no clips.
std::vector<ClipRef> scan_clips(const std::string& folder, const SplitSpec* spec = nullptr);

struct DatasetClip {
  ClipRef ref;
  Motion motion;  // prepared: T-pose dropped, resampled
};

struct DatasetOptions {
  double fps = 30.0;
  bool drop_tpose = true;
  std::optional<SplitSpec> split;  // nullopt: each folder's own rule
  std::string smpl_model;
};

/// Reads and prepares one clip.
Motion prepare_motion(const Motion& raw, const DatasetOptions& options);

/// Loads every clip of the given splits; `progress(done, total)` is called after each.
std::vector<DatasetClip> load_clips(const std::vector<ClipRef>& refs, const DatasetOptions& options,
                             const std::function<void(int, int)>& progress = {});

/// The joints that move anywhere in `clips` (non-root, three rotation channels), in skeleton order.
std::vector<int> select_moving_joints(const std::vector<DatasetClip>& clips, double tolerance_rad = 1e-3);

/// A window of T frames of clip `clip` starting at `start`.
struct WindowRef {
  int clip = 0;
  int start = 0;
};
/// Every window of length T with the given stride, in clip order.
std::vector<WindowRef> sliding_windows(const std::vector<int>& clip_lengths, int T, int stride);
/// `count` windows drawn uniformly (clip, then start) among clips of at least T frames; seeded.
std::vector<WindowRef> draw_windows(const std::vector<int>& clip_lengths, int T, int count, unsigned long long seed);

}  // namespace mdn
