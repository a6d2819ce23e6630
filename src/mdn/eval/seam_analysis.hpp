// Whether window seams show: whole clips denoised by a windowed method, with the acceleration
// error measured separately near the seams and elsewhere.
//
// Contract. Every clip gets the protocol's noise (seed `seed * 1000003 + 29 + clip index`) on its
// body pose, is denoised whole by `method`, and each interior frame's acceleration error (mean
// over joints of the distance between the second differences of estimated and clean joint
// positions, mm/frame^2, as the protocol's accel) is counted "near" when it lies within `radius`
// frames of a window edge that falls inside the clip (the windows of denoise/windowing.hpp:
// `window` frames, a third of overlap), and "elsewhere" otherwise. The ratio near / elsewhere
// is 1 when seams are invisible. Only clips longer than a window plus two radii count, and the
// first and last `radius` frames of a clip (the clip's own ends, not seams) are left out. A method without windows (window 0) gets the layout of
// `nominal_window` so that its figures show the noise floor of the comparison.
#pragma once

#include <string>
#include <vector>

#include "mdn/data/dataset.hpp"
#include "mdn/denoise/method.hpp"
#include "mdn/noise/noise_model.hpp"

namespace mdn {

struct SeamFigures {
  std::string method;
  int window = 0;
  int clips = 0;
  long frames_near = 0, frames_elsewhere = 0;
  double accel_near = 0, accel_elsewhere = 0;
  /// The largest per-clip ratio near / elsewhere among clips with at least one seam.
  double worst_clip_ratio = 0;
};

SeamFigures seam_accel(const Method& method, const std::vector<DatasetClip>& clips, const std::vector<int>& joints, const NoiseSpec& noise,
                       unsigned long long seed, int radius = 5, int nominal_window = 60);

}  // namespace mdn

namespace mdn {
struct EvalOptions;
/// The seam figures of every method of `o.methods` (each as given; no tuning) on the test split
/// of `o.data`, under the paper protocol's noise (i.i.d. Gaussian, sigma 0.1).
std::vector<SeamFigures> run_seam_evaluation(const EvalOptions& o);
std::string seam_markdown(const std::vector<SeamFigures>& rows);
}  // namespace mdn
