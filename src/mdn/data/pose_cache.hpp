// PoseCache: the body poses of a folder of clips, prepared as the models see them (data/dataset.hpp:
// split, T-pose dropped, 30 fps) and packed once into one file, then read back window by window,
// so that training holds in memory the windows it reads, not the data.
//
// Contract. `open(folder, options, joint_names, cache_dir)` returns the cache of that folder for
// those options: the file `cache_dir/<hash of the folder's absolute path and the options>.poses`,
// used as it is when every clip it was built from is still there with the same size and
// modification time and no clip was added, else (re)built first. Building reads one clip at a time
// (memory does not grow with the folder), twice when the body joints are the ones that move in the
// training split, and writes the file atomically under an exclusive lock, so that ranks opening the
// same cache at once build it once. It holds what PriorData holds (the skeleton, the body joints,
// each joint's rotation in the first training frame, each clip's path, split and frames) and the
// per-channel mean and standard deviation of the training rows. `read(c, start, n)` returns rows
// [start, start + n) of clip c, the same doubles PriorData holds, read from the file (pread: the
// kernel's page cache keeps what was read, the process only the window), so the resident memory of
// a long run does not grow with the data; it is thread-safe.
// Errors are InputErrors naming the folder or clip (as PriorData's), or the cache file.
// `default_pose_cache_dir()`: $MDN_CACHE, else $XDG_CACHE_HOME/mdn, else ~/.cache/mdn.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mdn/core/rotation.hpp"
#include "mdn/core/skeleton.hpp"
#include "mdn/data/dataset.hpp"
#include "mdn/data/pose_vector.hpp"

namespace mdn {

struct PoseCacheClip {
  std::string path;
  Split split = Split::Train;
  int64_t rows = 0;
  int64_t offset = 0;  // of its first value, in doubles from the start of the data
};

class PoseCache {
 public:
  static PoseCache open(const std::string& folder, const DatasetOptions& options, const std::vector<std::string>* joint_names,
                        const std::string& cache_dir, bool quiet);
  PoseCache(PoseCache&&) noexcept;
  PoseCache& operator=(PoseCache&&) noexcept;
  ~PoseCache();

  const std::string& folder() const { return folder_; }
  const std::string& file() const { return file_; }
  const Skeleton& skeleton() const { return skeleton_; }
  const std::vector<int>& body_joints() const { return body_joints_; }
  const std::vector<Quat>& fixed_rotations() const { return fixed_rotations_; }
  double fps() const { return fps_; }
  int cols() const { return 3 * static_cast<int>(body_joints_.size()); }
  const std::vector<PoseCacheClip>& clips() const { return clips_; }
  /// The clips of split `s`, in path order.
  std::vector<int> of_split(Split s) const;
  std::vector<std::string> paths_of_split(Split s) const;
  const Eigen::RowVectorXd& train_mean() const { return mean_; }
  const Eigen::RowVectorXd& train_sd() const { return sd_; }
  PoseMatrix read(int clip, int64_t start, int64_t n) const;

 private:
  PoseCache() = default;
  void attach(const std::string& file);
  std::string folder_, file_;
  Skeleton skeleton_;
  std::vector<int> body_joints_;
  std::vector<Quat> fixed_rotations_;
  double fps_ = 30;
  std::vector<PoseCacheClip> clips_;
  Eigen::RowVectorXd mean_, sd_;
  int fd_ = -1;
};

std::string default_pose_cache_dir();

}  // namespace mdn
