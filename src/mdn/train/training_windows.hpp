// What every denoiser trainer draws each step: training windows (with augmentation) and the noise
// put on them.
//
// Contract. `WindowSampler::draw` picks a training clip of a pose cache (data/pose_cache.hpp) in
// proportion to its length and a start uniformly, and reads the frames it spans (without
// augmentation: an exact slice, from a whole frame);
// with augmentation the window is played at a speed log-uniform in [0.8, 1.25] from a start drawn
// continuously (Catmull-Rom resampling of the continuous axis-angle tracks; on a clip too short
// for 1.25, up to the fastest it holds), reversed in time half of the time, and mirrored left/right
// half of the time where the selection has a mirror. `corrupt_window` draws one noise model:
// i.i.d. Gaussian with sigma from `sigma_draw` ("uniform" in [sigma_min, sigma_hi] or "log"
// log-uniform), and for a mixture, in the share 1 - gaussian_share, one of `others` with random
// parameters; spikes and dropout windows get a light Gaussian on top ("uniform" U(0, 0.05), "log"
// log-uniform in [sigma_min, 0.05], or "none"). The noise is added in `space` (noise/noise_model.hpp).
// `window_rng(seed, epoch, step, index)` is the generator of one window of one step's global
// batch: a window's draw does not depend on which rank of a data-parallel run draws it, so N ranks
// drawing their slices of a batch draw the batch one process draws.
#pragma once

#include <ATen/core/Generator.h>

#include <random>
#include <string>
#include <vector>

#include "mdn/data/mirror.hpp"
#include "mdn/data/pose_cache.hpp"
#include "mdn/noise/noise_model.hpp"

namespace mdn {

class WindowSampler {
 public:
  /// Draws from the training clips of `poses` (read window by window; it must outlive the
  /// sampler). Every clip longer than the window is drawn (Bandai's dashes and runs are 67-119
  /// frames). InputError when none is. `mirror` null: no augmentation.
  WindowSampler(const PoseCache& poses, int T, const Mirror* mirror);
  PoseMatrix draw(std::mt19937_64& rng) const;
  /// Frames of the training clips.
  long frames() const { return frames_; }

 private:
  const PoseCache& poses_;
  std::vector<int> train_;
  long frames_ = 0;
  int T_;
  const Mirror* mirror_;
  std::vector<int> eligible_;
  std::vector<double> weights_;
  std::vector<double> fastest_;  // per eligible clip: the fastest speed whose window it holds
  static constexpr double kSlowest = 0.8, kFastest = 1.25;
};

struct NoiseDraw {
  std::string noise = "mixture";         // mixture | gaussian
  std::string sigma_draw = "uniform";    // uniform | log
  std::string mixture_jitter = "uniform";  // uniform | log | none
  double sigma_min = 0.01, gaussian_share = 0.55;
  std::vector<NoiseKind> others;          // the mixture's other models
  NoiseSpace space = NoiseSpace::AxisAngle;
};

std::mt19937_64 window_rng(unsigned long long seed, int epoch, int step, int index);
/// A LibTorch CPU generator seeded from (seed, epoch, step), for the draws of a step made in tensors.
at::Generator torch_generator(unsigned long long seed, int epoch, int step);

/// The mixture's other noise models from their names; InputError for a name that is not one.
std::vector<NoiseKind> mixture_kinds(const std::vector<std::string>& names);
NoiseSpec draw_noise(const NoiseDraw& d, double sigma_hi, std::mt19937_64& rng);
/// Draws a noise model and adds it to `window`; returns what was drawn.
NoiseSpec corrupt_window(PoseMatrix& window, double fps, const NoiseDraw& d, double sigma_hi, std::mt19937_64& rng);

}  // namespace mdn
