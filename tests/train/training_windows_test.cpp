// The training windows (train/training_windows.hpp) on real Bandai clips: every clip longer than
// the window is drawn, a 70-frame dash beside a 195-frame walk included (Bandai's dashes and most
// of its runs are shorter than two windows), each draw without augmentation is a slice (from a whole frame) of
// a training clip as the pose cache reads it, and with augmentation a clip too short for the
// fastest speed is still drawn without reading beyond its frames.
#include "mdn/train/training_windows.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;
namespace fs = std::filesystem;

namespace {

constexpr int kWindow = 60;

std::string copied_bandai(const std::string& data, const std::vector<std::string>& files) {
  const std::string d = temp_dir("windows_data");
  for (const auto& f : files) fs::copy_file(fs::path(data) / "bandai" / f, fs::path(d) / f);
  return d;
}

// The clip and first frame of which `w` is a slice (to rounding: the draw passes through
// make_axis_angle_continuous), or {-1, -1}.
std::pair<int, int> slice_of(const PoseCache& c, const PoseMatrix& w) {
  for (int k = 0; k < static_cast<int>(c.clips().size()); ++k) {
    const int rows = static_cast<int>(c.clips()[k].rows);
    const PoseMatrix all = c.read(k, 0, rows);
    for (int s = 0; s + kWindow <= rows; ++s)
      if ((all.middleRows(s, kWindow) - w).cwiseAbs().maxCoeff() < 1e-12) return {k, s};
  }
  return {-1, -1};
}

}  // namespace

TEST(TrainingWindows, DrawsEveryClipLongerThanTheWindowAsSlicesFromWholeFrames) {
  MDN_REQUIRE_DATA(data);
  const std::string folder = copied_bandai(data, {"dataset-1_dash_masculinity_001.bvh", "dataset-1_walk_normal_001.bvh"});
  const PoseCache c = PoseCache::open(folder, DatasetOptions{}, nullptr, temp_dir("windows_cache"), true);
  ASSERT_EQ(c.of_split(Split::Train).size(), 2u) << "both styles are training styles of PROTOCOL.md's Bandai split";
  int dash = -1;
  for (int k = 0; k < 2; ++k)
    if (c.clips()[k].rows < 2 * kWindow) dash = k;
  ASSERT_GE(dash, 0);
  ASSERT_GT(c.clips()[dash].rows, kWindow);
  const WindowSampler sampler(c, kWindow, nullptr);
  int from_dash = 0;
  for (int i = 0; i < 400; ++i) {
    auto rng = window_rng(7, 0, i, 0);
    const PoseMatrix w = sampler.draw(rng);
    const auto [clip, start] = slice_of(c, w);
    ASSERT_GE(clip, 0) << "draw " << i << " is not a slice of a training clip";
    from_dash += clip == dash;
  }
  // The dash holds 11 of the 147 window starts of the two clips.
  EXPECT_GT(from_dash, 10);
  EXPECT_LT(from_dash, 60);
}

TEST(TrainingWindows, AugmentedDrawsFitAClipTooShortForTheFastestSpeed) {
  MDN_REQUIRE_DATA(data);
  const std::string folder = copied_bandai(data, {"dataset-1_dash_masculinity_001.bvh"});
  const PoseCache c = PoseCache::open(folder, DatasetOptions{}, nullptr, temp_dir("windows_cache"), true);
  ASSERT_LT(c.clips()[0].rows, 1.25 * (kWindow - 1) + 2) << "the clip must be too short for speed 1.25";
  const Mirror mirror = find_mirror(c.skeleton(), c.body_joints());
  std::unique_ptr<WindowSampler> sampler;
  ASSERT_NO_THROW(sampler = std::make_unique<WindowSampler>(c, kWindow, &mirror));
  int resampled = 0;
  for (int i = 0; i < 200; ++i) {
    auto rng = window_rng(3, 1, i, 0);
    PoseMatrix w;
    ASSERT_NO_THROW(w = sampler->draw(rng)) << "draw " << i << " reads beyond the clip";
    ASSERT_EQ(w.rows(), kWindow);
    ASSERT_TRUE(w.allFinite());
    resampled += slice_of(c, w).first < 0;
  }
  EXPECT_GT(resampled, 150) << "speeds other than 1 (and reversal, mirroring) make most draws no exact slice";
}
