#include "mdn/denoise/denoiser.hpp"

namespace mdn {

Motion denoise_motion(Denoiser& method, const Motion& noisy, const std::vector<int>& joints, const DenoiseMotionOptions& options) {
  Motion out = noisy;
  const PoseMatrix pose = body_pose(noisy, joints);
  set_body_pose(out, joints, method.denoise(pose, noisy.fps()));
  if (options.keep_root || noisy.num_frames() == 0) return out;
  const int F = noisy.num_frames();
  Track pos(F, 3), quat(F, 4);
  Quat prev = noisy.rotation(0, 0);
  for (int f = 0; f < F; ++f) {
    pos.row(f) = noisy.translation(f, 0).transpose();
    const Quat q = same_hemisphere(noisy.rotation(f, 0), prev);
    quat.row(f) << q.w(), q.x(), q.y(), q.z();
    prev = q;
  }
  auto fp = method.filter_track(pos, noisy.fps());
  auto fq = method.filter_track(quat, noisy.fps());
  if (!fp || !fq) return out;
  // Only the root's position channels carry its translation; a root without them keeps its offset.
  bool has_position = false;
  for (Channel c : noisy.skeleton().joint(0).channels) has_position = has_position || !is_rotation(c);
  for (int f = 0; f < F; ++f) {
    if (has_position) out.translation(f, 0) = fp->row(f).transpose();
    const Quat q((*fq)(f, 0), (*fq)(f, 1), (*fq)(f, 2), (*fq)(f, 3));
    out.rotation(f, 0) = q.norm() > 1e-12 ? q.normalized() : noisy.rotation(f, 0);
  }
  return out;
}

}  // namespace mdn
