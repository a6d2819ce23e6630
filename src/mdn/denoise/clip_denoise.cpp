#include "mdn/denoise/clip_denoise.hpp"

#include <cmath>

#include "mdn/core/motion_analysis.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

namespace {

Motion denoise_at_rate(Denoiser& d, const Motion& clip, const std::vector<int>& joints, const DenoiseMotionOptions& o) {
  const double fps = d.required_fps();
  if (fps <= 0 || std::abs(clip.fps() - fps) < 1e-6 * fps) return denoise_motion(d, clip, joints, o);
  const Motion low = resample(clip, fps);
  const Motion den = denoise_motion(d, low, joints, o);
  const Motion back = resample(den, clip.fps());
  Motion out = clip;
  const int n = back.num_frames();
  for (int f = 0; f < out.num_frames() && n > 0; ++f) {
    const int g = std::min(f, n - 1);
    for (int j : joints) out.rotation(f, j) = back.rotation(g, j);
    if (!o.keep_root) {
      out.rotation(f, 0) = back.rotation(g, 0);
      out.translation(f, 0) = back.translation(g, 0);
    }
  }
  return out;
}

}  // namespace

Motion denoise_clip(Denoiser& method, const Motion& clip, const std::vector<int>& joints, const ClipDenoiseOptions& options) {
  const DenoiseMotionOptions o{options.keep_root};
  if (!has_reference_tpose(clip)) return denoise_at_rate(method, clip, joints, o);
  const Motion body = denoise_at_rate(method, clip.slice(1, clip.num_frames()), joints, o);
  Motion out = clip;
  for (int f = 1; f < clip.num_frames(); ++f)
    for (int j = 0; j < clip.num_joints(); ++j) {
      out.rotation(f, j) = body.rotation(f - 1, j);
      out.translation(f, j) = body.translation(f - 1, j);
    }
  return out;
}

std::vector<int> nonfinite_frames(const Motion& m) {
  std::vector<int> out;
  for (int f = 0; f < m.num_frames(); ++f)
    for (int j = 0; j < m.num_joints(); ++j)
      if (!m.rotation(f, j).coeffs().allFinite() || !m.translation(f, j).allFinite()) {
        out.push_back(f);
        break;
      }
  return out;
}

Motion fill_nonfinite(const Motion& m, const std::string& name) {
  Motion out = m;
  const int F = m.num_frames(), J = m.num_joints();
  for (int j = 0; j < J; ++j) {
    auto bad = [&](int f) { return !m.rotation(f, j).coeffs().allFinite() || !m.translation(f, j).allFinite(); };
    int last_good = -1;
    for (int f = 0; f <= F; ++f) {
      if (f < F && bad(f)) continue;
      if (f - last_good > 1) {
        if (last_good < 0 && f >= F) throw InputError(name, "joint '" + m.skeleton().joint(j).name + "' has no finite frame to fill from");
        for (int g = last_good + 1; g < f; ++g) {
          if (last_good < 0) {
            out.rotation(g, j) = m.rotation(f, j);
            out.translation(g, j) = m.translation(f, j);
          } else if (f >= F) {
            out.rotation(g, j) = m.rotation(last_good, j);
            out.translation(g, j) = m.translation(last_good, j);
          } else {
            const double w = static_cast<double>(g - last_good) / (f - last_good);
            out.rotation(g, j) = slerp(m.rotation(last_good, j), m.rotation(f, j), w);
            out.translation(g, j) = (1 - w) * m.translation(last_good, j) + w * m.translation(f, j);
          }
        }
      }
      last_good = f;
    }
  }
  return out;
}

}  // namespace mdn
