// The evaluation protocols of PROTOCOL.md: a set of windows drawn from a split, a noise model,
// and the table of every method measured the same way.
//
// Contract. `build_window_set` draws `windows` windows of `length` frames uniformly (clip, then
// start) with `seed`, from clips prepared as the dataset prepares them (30 fps, T-pose dropped),
// and adds noise with seed `seed * 1000003 + 17 + i` to window i; root and non-body joints keep
// their clean values. `evaluate_method` runs a method on every window on the calling thread and
// averages the metrics; ms/clip is the mean wall time of one window's denoise call. Each window
// reaches the method as the body-pose track of its skeleton (denoise/method.hpp), noise and all.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mdn/data/dataset.hpp"
#include "mdn/denoise/method.hpp"
#include "mdn/eval/metrics.hpp"
#include "mdn/noise/noise_model.hpp"

namespace mdn {

struct WindowSetSpec {
  int windows = 100;
  int length = 60;
  NoiseSpec noise;
  unsigned long long seed = 0;
};

struct EvalWindow {
  Motion clean_motion;
  PoseMatrix clean, noisy;
  Eigen::MatrixX3d clean_positions_mm;
  int clip = 0, start = 0;
};

struct WindowSet {
  WindowSetSpec spec;
  std::vector<int> joints;
  std::vector<EvalWindow> windows;
  double fps = 30;
};

WindowSet build_window_set(const std::vector<DatasetClip>& clips, const std::vector<int>& joints, const WindowSetSpec& spec);

struct MethodRow {
  std::string method;
  std::string chosen_on_validation;  // parameters picked on validation ("" when given or none)
  std::vector<std::pair<std::string, double>> validation_scores;  // each grid candidate and its validation score
  double mse = 0, grad = 0, lap = 0, mpjpe_mm = 0, accel = 0, ms_per_clip = 0;
  double mpjpe_p95 = 0, mpjpe_max = 0;  // over frames
  double worst_window_mpjpe = 0;          // the largest window MPJPE (do-no-harm: compare with noisy's)
  int worst_window = -1;                  // its index in the window set
};

MethodRow evaluate_method(const Method& method, const WindowSet& set);

}  // namespace mdn
