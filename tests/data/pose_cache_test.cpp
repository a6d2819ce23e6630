// The packed pose cache (data/pose_cache.hpp) on real clips: it holds exactly the rows, body
// joints and first-frame rotations the in-memory path computes (load_clips, select_moving_joints,
// body_pose), the mean and deviation of the training rows; it is reused while the folder is
// unchanged and rebuilt when a clip is touched, added or removed, or the file is truncated.
#include "mdn/data/pose_cache.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "mdn/core/motion_analysis.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;
namespace fs = std::filesystem;

namespace {

long long mtime_ns(const std::string& path) {
  struct stat st {};
  ::stat(path.c_str(), &st);
  return st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
}

std::string copied_cmu(const std::string& data, const std::vector<std::string>& clips) {
  const std::string d = temp_dir("cache_data");
  for (const auto& c : clips) fs::copy_file(fs::path(data) / "cmu" / c, fs::path(d) / fs::path(c).filename());
  return d;
}

}  // namespace

TEST(PoseCache, HoldsExactlyWhatTheInMemoryPathComputes) {
  MDN_REQUIRE_DATA(data);
  const std::string folder = small_cmu_data(data), cache = temp_dir("cache");
  const PoseCache c = PoseCache::open(folder, DatasetOptions{}, nullptr, cache, true);
  const auto refs = scan_clips(folder);
  const auto clips = load_clips(refs, DatasetOptions{});
  std::vector<DatasetClip> train;
  for (const auto& x : clips)
    if (x.ref.split == Split::Train) train.push_back(x);
  const std::vector<int> body = select_moving_joints(train);
  EXPECT_EQ(c.body_joints(), body);
  ASSERT_EQ(c.clips().size(), clips.size());
  EXPECT_EQ(c.skeleton().num_joints(), clips[0].motion.skeleton().num_joints());
  for (int j = 0; j < c.skeleton().num_joints(); ++j) EXPECT_TRUE(c.fixed_rotations()[j].isApprox(train[0].motion.rotations_of(0)[j], 0)) << j;
  PoseMatrix all_train(0, c.cols());
  for (size_t i = 0; i < clips.size(); ++i) {
    const PoseMatrix p = body_pose(clips[i].motion, body);
    ASSERT_EQ(c.clips()[i].rows, p.rows());
    EXPECT_EQ(c.clips()[i].split, clips[i].ref.split);
    EXPECT_TRUE(c.read(static_cast<int>(i), 0, p.rows()) == p) << clips[i].ref.path << ": the cached rows differ";
    EXPECT_TRUE(c.read(static_cast<int>(i), 7, 30) == p.middleRows(7, 30));
    if (clips[i].ref.split == Split::Train) {
      all_train.conservativeResize(all_train.rows() + p.rows(), Eigen::NoChange);
      all_train.bottomRows(p.rows()) = p;
    }
  }
  const Eigen::RowVectorXd mean = all_train.colwise().mean();
  const Eigen::RowVectorXd sd = ((all_train.rowwise() - mean).array().square().colwise().mean()).sqrt();
  EXPECT_LT((c.train_mean() - mean).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((c.train_sd() - sd).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_THROW(c.read(0, c.clips()[0].rows - 2, 3), std::out_of_range);
  // A given joint selection (a prior's): those joints, in that order.
  const std::vector<std::string> names = {c.skeleton().joint(body[3]).name, c.skeleton().joint(body[0]).name};
  const PoseCache named = PoseCache::open(folder, DatasetOptions{}, &names, cache, true);
  EXPECT_EQ(named.body_joints(), (std::vector<int>{body[3], body[0]}));
  EXPECT_NE(named.file(), c.file());
  EXPECT_TRUE(named.read(0, 0, 5) == body_pose(clips[0].motion, {body[3], body[0]}).topRows(5));
}

TEST(PoseCache, IsReusedUntilAClipChangesAndRebuiltWhenOneDoes) {
  MDN_REQUIRE_DATA(data);
  const std::string folder = copied_cmu(data, {"06/06_01.bvh", "06/06_02.bvh", "07/07_01.bvh", "08/08_01.bvh"}), cache = temp_dir("cache");
  std::string file;
  {
    const PoseCache c = PoseCache::open(folder, DatasetOptions{}, nullptr, cache, true);
    file = c.file();
    EXPECT_EQ(c.clips().size(), 4u);
  }
  const long long built = mtime_ns(file);
  EXPECT_EQ(mtime_ns(PoseCache::open(folder, DatasetOptions{}, nullptr, cache, true).file()), built) << "an unchanged folder rebuilt its cache";
  // Touched: rebuilt.
  const auto touched = fs::last_write_time(folder + "/06_02.bvh");
  fs::last_write_time(folder + "/06_02.bvh", touched + std::chrono::seconds(5));
  long long last = mtime_ns(PoseCache::open(folder, DatasetOptions{}, nullptr, cache, true).file());
  EXPECT_NE(last, built);
  // Added: rebuilt with it.
  fs::copy_file(fs::path(data) / "cmu/06/06_03.bvh", folder + "/06_03.bvh");
  {
    const PoseCache c = PoseCache::open(folder, DatasetOptions{}, nullptr, cache, true);
    EXPECT_EQ(c.clips().size(), 5u);
    EXPECT_NE(mtime_ns(c.file()), last);
    last = mtime_ns(c.file());
  }
  // Removed: rebuilt without it.
  fs::remove(folder + "/06_01.bvh");
  {
    const PoseCache c = PoseCache::open(folder, DatasetOptions{}, nullptr, cache, true);
    EXPECT_EQ(c.clips().size(), 4u);
    EXPECT_EQ(c.paths_of_split(Split::Train).size(), 2u);
    last = mtime_ns(c.file());
  }
  // A truncated cache file (a disk that filled up, a copy cut short): rebuilt, not trusted.
  fs::resize_file(file, fs::file_size(file) / 2);
  const PoseCache c = PoseCache::open(folder, DatasetOptions{}, nullptr, cache, true);
  EXPECT_EQ(c.clips().size(), 4u);
  EXPECT_EQ(c.read(0, 0, 3).rows(), 3);
}
