// The outlier repair against the motion it should restore: held frames and rotation spikes put
// into a known smooth track (and into shared clips by the protocol's noise models) come back near
// the clean values, every other frame bit for bit; Gaussian noise and runs the rule must keep
// (too long, reaching the end) are left alone; "repair" in a method string.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "mdn/core/rotation.hpp"
#include "mdn/data/dataset.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/denoise/outlier_repair.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

// Four joints turning smoothly, as a walk turns its legs: up to 0.6 rad about each axis, at
// 0.15 to 0.6 Hz at 30 fps.
Track smooth_track(int frames) {
  Track x(frames, 12);
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < 12; ++c) x(t, c) = 0.6 * std::sin(0.03 * t * (1 + c % 4) + c) + 0.1 * c / 12.0;
  return x;
}

double angle_between(const Track& a, const Track& b, int t, int col) {
  return rotation_angle_between(axis_angle_to_quat(a.block<1, 3>(t, col).transpose()), axis_angle_to_quat(b.block<1, 3>(t, col).transpose()));
}

}  // namespace

TEST(OutlierRepair, HeldFramesAreRebuiltAndOtherFramesKept) {
  const Track clean = smooth_track(120);
  Track held = clean;
  for (int t = 40; t < 48; ++t) held.row(t) = clean.row(39);
  held(44, 3) += 1e-12;  // a file that wrote one of the held rotations another way (a 360-degree wrap) reads back this close
  Track repaired = held;
  const OutlierRepairCount count = repair_pose_outliers(repaired, 30.0);
  EXPECT_EQ(count.held_frames, 8);
  EXPECT_EQ(count.spikes, 0);
  double worst_held = 0, worst_repaired = 0;
  for (int t = 40; t < 48; ++t)
    for (int c = 0; c < 12; ++c) {
      worst_held = std::max(worst_held, std::abs(held(t, c) - clean(t, c)));
      worst_repaired = std::max(worst_repaired, std::abs(repaired(t, c) - clean(t, c)));
    }
  EXPECT_GT(worst_held, 0.1);
  EXPECT_LT(worst_repaired, 0.01) << "a cubic through the velocities at the run's ends follows a smooth motion";
  for (int t = 0; t < 120; ++t) {
    if (t < 40 || t >= 48) {
      EXPECT_TRUE(repaired.row(t) == clean.row(t)) << "frame " << t;
    }
  }
}

TEST(OutlierRepair, KeepsHoldsThatMayBeRealStillness) {
  Track x = smooth_track(150);
  for (int t = 20; t < 20 + 31; ++t) x.row(t) = x.row(19);  // longer than a second at 30 fps
  for (int t = 140; t < 150; ++t) x.row(t) = x.row(139);   // reaches the last frame
  Track repaired = x;
  EXPECT_EQ(repair_pose_outliers(repaired, 30.0).held_frames, 0);
  EXPECT_TRUE(repaired == x);
  // The same 31 frames are within a second at 60 fps.
  EXPECT_EQ(repair_pose_outliers(repaired, 60.0).held_frames, 31);
}

TEST(OutlierRepair, SpikesAreReplacedAndNeighboursKept) {
  const Track clean = smooth_track(100);
  Track spiky = clean;
  const std::vector<std::pair<int, int>> spikes{{30, 0}, {31, 6}, {70, 9}};  // frame, column
  for (const auto& [t, col] : spikes) {
    const Quat e = axis_angle_to_quat(Vec3(0.5, 0.0, 0.0)) * axis_angle_to_quat(clean.block<1, 3>(t, col).transpose());
    spiky.block<1, 3>(t, col) = axis_angle_near(e, clean.block<1, 3>(t, col).transpose()).transpose();
  }
  Track repaired = spiky;
  const OutlierRepairCount count = repair_pose_outliers(repaired, 30.0);
  EXPECT_EQ(count.held_frames, 0);
  EXPECT_EQ(count.spikes, 3);
  for (const auto& [t, col] : spikes) {
    EXPECT_NEAR(angle_between(spiky, clean, t, col), 0.5, 1e-9);
    EXPECT_LT(angle_between(repaired, clean, t, col), 0.02) << "frame " << t << " column " << col;
  }
  int changed = 0;
  for (int t = 0; t < 100; ++t)
    for (int c = 0; c < 12; ++c) changed += repaired(t, c) != spiky(t, c);
  EXPECT_EQ(changed, 3 * 3) << "only the spiked joint-frames change";
}

TEST(OutlierRepair, LeavesGaussianNoiseAndEndsAlone) {
  std::mt19937 rng(5);
  for (const double sigma : {0.02, 0.1, 0.2}) {
    std::normal_distribution<double> n(0, sigma);
    Track x = smooth_track(600);
    for (int t = 0; t < x.rows(); ++t)
      for (int c = 0; c < x.cols(); ++c) x(t, c) += n(rng);
    Track repaired = x;
    const OutlierRepairCount count = repair_pose_outliers(repaired, 30.0);
    EXPECT_EQ(count.spikes + count.held_frames, 0) << "sigma " << sigma;
  }
  Track x = smooth_track(40);
  x(0, 0) += 0.8, x(39, 3) += 0.8;  // one side only: a spike or a turn
  Track repaired = x;
  EXPECT_EQ(repair_pose_outliers(repaired, 30.0).spikes, 0);
}

TEST(OutlierRepair, RestoresSharedClipsFromTheProtocolNoise) {
  MDN_REQUIRE_DATA(data);
  // The squared geodesic angle summed over joint-frames (the Bandai protocol's MSE, times 3 x count).
  const auto geodesic_error = [](const Track& a, const Track& b) {
    double sum = 0;
    for (int t = 0; t < a.rows(); ++t)
      for (int col = 0; col + 3 <= a.cols(); col += 3) sum += std::pow(angle_between(a, b, t, col), 2);
    return sum;
  };
  for (const std::string file : {"cmu/02/02_01.bvh", "bandai/dataset-1_walk_angry_001.bvh"}) {
    const auto clips = load_clips({ClipRef{data + "/" + file, "", Split::Test}}, DatasetOptions{});
    const Motion& clean = clips.at(0).motion;
    const std::vector<int> joints = default_body_joints(clean);
    const PoseMatrix truth = body_pose(clean, joints);
    for (const NoiseKind kind : {NoiseKind::Spikes, NoiseKind::Dropout}) {
      NoiseSpec spec;
      spec.kind = kind;
      spec.space = default_noise_space({&clean}, joints);  // the protocol's: R exp(e) on Bandai
      PoseMatrix noisy = truth;
      std::mt19937_64 rng(11);
      add_noise(noisy, clean.fps(), spec, rng);
      Track repaired = noisy;
      repair_pose_outliers(repaired, clean.fps());
      const double before = geodesic_error(noisy, truth), after = geodesic_error(repaired, truth);
      std::printf("%s %s: squared geodesic error %.3f -> %.3f\n", file.c_str(), noise_kind_name(kind).c_str(), before, after);
      if (kind == NoiseKind::Dropout) {
        // A held run of up to 10 frames (a third of a second) is bridged by a cubic that cannot
        // know what a fast step did inside it.
        EXPECT_LT(after, 0.3 * before) << file << " dropout: error " << before << " -> " << after;
        continue;
      }
      // Spikes (0.5 rad): each one between two clean frames comes back to within 0.1 rad; the clean joint-frames stay as they
      // were. (End frames and two spikes in a row are left to the method, by the rule.)
      int isolated = 0, restored = 0, clean_changed = 0;
      for (int t = 0; t < repaired.rows(); ++t)
        for (int col = 0; col + 3 <= repaired.cols(); col += 3) {
          const bool spiked = angle_between(noisy, truth, t, col) > 0.25;
          if (!spiked) {
            clean_changed += repaired.block<1, 3>(t, col) != noisy.block<1, 3>(t, col);
            continue;
          }
          if (t == 0 || t + 1 == repaired.rows() || angle_between(noisy, truth, t - 1, col) > 0.25 || angle_between(noisy, truth, t + 1, col) > 0.25) continue;
          ++isolated;
          restored += angle_between(repaired, truth, t, col) < 0.1;  // the neighbours' halfway rotation misses a fast motion's curve
        }
      EXPECT_GT(isolated, 20) << file;
      EXPECT_EQ(restored, isolated) << file;
      EXPECT_EQ(clean_changed, 0) << file;
      EXPECT_LT(after, 0.2 * before) << file;
    }
  }
}

TEST(OutlierRepair, IsAKeyOfEveryMethodString) {
  const MethodRegistry r = classical_registry();
  EXPECT_EQ(r.make("gaussian:sigma=2:repair=1")->name(), "gaussian:sigma=2:repair=1");
  EXPECT_EQ(r.make("gaussian:sigma=2:repair=0")->name(), "gaussian:sigma=2");
  EXPECT_TRUE(r.make("one-euro")->requirements().streams());
  EXPECT_FALSE(r.make("one-euro:repair=1")->requirements().streams()) << "the repair reads ahead";
  EXPECT_THROW(r.make("gaussian:repair=2"), InputError);

  // The repaired method is the filter on the repaired track.
  const Track clean = smooth_track(90);
  Track spiky = clean;
  spiky(45, 4) += 0.9;
  TrackInfo info;
  info.fps = 30;
  Track repaired = spiky;
  repair_pose_outliers(repaired, 30.0);
  EXPECT_TRUE(r.make("gaussian:sigma=2:repair=1")->denoise(spiky, info) == r.make("gaussian:sigma=2")->denoise(repaired, info));
  info.kind = TrackKind::RootPosition;  // only body poses are repaired
  EXPECT_TRUE(r.make("gaussian:sigma=2:repair=1")->denoise(spiky, info) == r.make("gaussian:sigma=2")->denoise(spiky, info));
}

TEST(OutlierRepair, LeavesAFastStopAlone) {
  // A joint turning 0.8 rad a frame that stops dead: d at the stop is 0.4 rad, over the floor,
  // but its neighbours' halfway rotations are not pulled back: a kink, not a spike.
  Track x = Track::Zero(60, 3);
  for (int t = 0; t < 60; ++t) x(t, 1) = 0.8 * std::min(t, 30);
  for (int t = 0; t < 60; ++t) x(t, 0) = 0.1 * std::sin(0.05 * t);
  Track repaired = x;
  EXPECT_EQ(repair_pose_outliers(repaired, 30.0).spikes, 0);
  EXPECT_TRUE(repaired == x);
}
