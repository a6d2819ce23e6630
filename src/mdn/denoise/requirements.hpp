// What a configured method accepts, stated once, and checked against a clip's description
// before any data flows. Public header (include/mdn/mdn.hpp).
//
// Contract. `check` returns an empty string when a clip of that description can be served, else
// one sentence saying why not (the first reason found): a kind the method does not take, a joint
// it needs that the skeleton lacks (named), a joint it needs without three rotation channels, a
// frame rate at or below the method's lower bound (a low-pass cutoff's Nyquist limit). A method
// with `fps` set runs at that rate: clips at another rate are resampled to it and back
// (denoise/clip_denoise.hpp), so their own rate is not refused. `require` is `check` as an
// InputError naming the clip.
#pragma once

#include <string>
#include <vector>

#include "mdn/core/clip_description.hpp"

namespace mdn {

struct MethodRequirements {
  std::vector<ClipKind> kinds{ClipKind::Rotations, ClipKind::Keypoints};
  /// Filters any channel on its own (the classical filters): the root's position and orientation
  /// and keypoint coordinates too. False: only the body pose it was made for.
  bool any_channels = true;
  /// Body joints the method needs, by name, in the order of its pose vector; empty: any selection.
  std::vector<std::string> joints;
  /// The rate the method runs at; 0: the clip's own rate.
  double fps = 0;
  /// The method needs a rate above this; 0: no bound. `min_fps_reason` says why, in words.
  double min_fps = 0;
  std::string min_fps_reason;
  /// Frames per window for methods that run a clip as cross-faded windows (denoise/windowing.hpp);
  /// 0: the method sees the whole track at once.
  int window = 0;
  /// Streaming methods: frames between a pushed frame and its estimate (0: causal); -1: no stream.
  int lookahead = -1;
  /// Learned keypoint methods: the layouts the default method may choose it for
  /// (denoise/default_method.hpp), those it was measured on against the classical filters; it
  /// serves any layout by name. Empty: not such a method.
  std::vector<std::string> default_layouts;

  bool streams() const { return lookahead >= 0; }
  bool accepts(ClipKind k) const;
  /// The rate a track of a clip at `clip_fps` is run at.
  double run_fps(double clip_fps) const { return fps > 0 ? fps : clip_fps; }
  std::string check(const ClipDescription& desc) const;
  /// InputError(clip_name, check(desc)) unless check(desc) is empty.
  void require(const ClipDescription& desc, const std::string& clip_name) const;
};

}  // namespace mdn
