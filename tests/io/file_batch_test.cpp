// The batch planner (io/file_batch.hpp) on a hand-made tree: which files a folder, a glob and a
// list name, where their outputs go, that shards are disjoint and together take every file, and
// the inputs it refuses.
#include "mdn/io/file_batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "mdn/io/input_error.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;
namespace fs = std::filesystem;

namespace {

std::string make_tree() {
  const std::string d = temp_dir("file_batch");
  for (const char* f : {"takes/a.bvh", "takes/B.BVH", "takes/s1/c.bvh", "takes/s1/deep/d.npz", "takes/s1/notes.txt", "takes/.hidden/e.bvh",
                        "takes/.f.bvh.tmp123_4", "takes/.g.bvh", "other/x.bvh", "other/y.npy", "openpose/0001_keypoints.json"}) {
    fs::create_directories(fs::path(d + "/" + f).parent_path());
    write_text(d + "/" + f, "x");
  }
  return d;
}

std::vector<std::string> relatives(const std::vector<BatchItem>& items) {
  std::vector<std::string> r;
  for (const auto& i : items) r.push_back(i.relative);
  return r;
}

}  // namespace

TEST(FileBatch, AFolderMirrorsItsTreeAndLeavesOutHiddenFilesOtherExtensionsAndTheOutputFolder) {
  const std::string d = make_tree();
  fs::create_directories(d + "/takes/clean/old");
  write_text(d + "/takes/clean/old/z.bvh", "x");
  const auto items = plan_file_batch({d + "/takes"}, d + "/takes/clean");
  EXPECT_EQ(relatives(items), (std::vector<std::string>{"B.BVH", "a.bvh", "s1/c.bvh", "s1/deep/d.npz"}));
  for (const auto& i : items) {
    EXPECT_EQ(fs::path(i.output), fs::path(d + "/takes/clean") / i.relative);
    EXPECT_EQ(fs::absolute(i.input).lexically_normal(), fs::absolute(d + "/takes/" + i.relative).lexically_normal());
  }
  FileBatchOptions bvh_only;
  bvh_only.extensions = {".bvh"};
  EXPECT_EQ(relatives(plan_file_batch({d + "/takes"}, d + "/takes/clean", bvh_only)), (std::vector<std::string>{"B.BVH", "a.bvh", "s1/c.bvh"}));
}

TEST(FileBatch, SiblingFoldersGlobsAndFilesMirrorBelowTheirCommonFolder) {
  const std::string d = make_tree();
  EXPECT_EQ(relatives(plan_file_batch({d + "/takes/s1", d + "/other"}, d + "/out")),
            (std::vector<std::string>{"other/x.bvh", "other/y.npy", "takes/s1/c.bvh", "takes/s1/deep/d.npz"}));
  EXPECT_EQ(relatives(plan_file_batch({d + "/takes/*.bvh"}, d + "/out")), (std::vector<std::string>{"a.bvh"}));
  EXPECT_EQ(relatives(plan_file_batch({d + "/takes/a.bvh", d + "/other/x.bvh", d + "/takes/a.bvh"}, d + "/out")),
            (std::vector<std::string>{"other/x.bvh", "takes/a.bvh"}));
  EXPECT_EQ(relatives(plan_file_batch({d + "/takes/s1/*"}, d + "/out")), (std::vector<std::string>{"c.bvh", "deep/d.npz"}));
}

TEST(FileBatch, ShardsAreDisjointBalancedAndTogetherTakeEveryFile) {
  const std::string d = temp_dir("file_batch_shards");
  for (int i = 0; i < 23; ++i) {
    fs::create_directories(d + "/in/s" + std::to_string(i % 4));
    write_text(d + "/in/s" + std::to_string(i % 4) + "/t" + std::to_string(i) + ".bvh", "x");
  }
  const auto all = relatives(plan_file_batch({d + "/in"}, d + "/out"));
  ASSERT_EQ(all.size(), 23u);
  for (int n : {1, 2, 5, 23, 30}) {
    std::multiset<std::string> seen;
    size_t smallest = all.size(), largest = 0;
    for (int k = 1; k <= n; ++k) {
      FileBatchOptions o;
      o.shard = k;
      o.shards = n;
      const auto part = relatives(plan_file_batch({d + "/in"}, d + "/out", o));
      EXPECT_EQ(part, relatives(plan_file_batch({d + "/in"}, d + "/out", o))) << "shard " << k << "/" << n << " is not deterministic";
      seen.insert(part.begin(), part.end());
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
    }
    EXPECT_EQ(std::vector<std::string>(seen.begin(), seen.end()), all) << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << n << " shards";
  }
  EXPECT_EQ(parse_shard("3/8"), std::make_pair(3, 8));
  for (const char* bad : {"0/4", "5/4", "1", "a/b", "1/0", "2/3x", ""}) EXPECT_THROW(parse_shard(bad), InputError) << bad;
}

TEST(FileBatch, RefusesAMissingInputAPatternMatchingNothingAndAnOutputOverTheInputs) {
  const std::string d = make_tree();
  EXPECT_THROW(plan_file_batch({d + "/nope"}, d + "/out"), InputError);
  EXPECT_THROW(plan_file_batch({d + "/takes/*.fbx"}, d + "/out"), InputError);
  EXPECT_THROW(plan_file_batch({d + "/takes"}, d + "/takes"), InputError);
  EXPECT_THROW(plan_file_batch({d + "/takes/a.bvh", d + "/other/x.bvh"}, d), InputError);
  EXPECT_TRUE(plan_file_batch({d + "/openpose"}, d + "/out").empty());
}

TEST(FileBatch, OneFolderOfOpenPoseJsonIsOneClipAndAnyOtherFolderABatch) {
  const std::string d = make_tree();
  EXPECT_FALSE(is_batch_input({d + "/openpose"}));
  EXPECT_FALSE(is_batch_input({d + "/takes/a.bvh"}));
  EXPECT_TRUE(is_batch_input({d + "/takes"}));
  EXPECT_TRUE(is_batch_input({d + "/takes/*.bvh"}));
  EXPECT_TRUE(is_batch_input({d + "/takes/a.bvh", d + "/other/x.bvh"}));
  write_text(d + "/openpose/extra.bvh", "x");
  EXPECT_TRUE(is_batch_input({d + "/openpose"}));
}
