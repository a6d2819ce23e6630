#include "mdn/denoise/pose_arrays.hpp"

#include <cmath>

#include "mdn/core/clip.hpp"
#include "mdn/core/clip_description.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

void read_pose(Motion& m, int f, const double* rotations, const double* translations, const std::string& name, long frame) {
  const int J = m.num_joints();
  auto where = [&](int j) { return "frame " + std::to_string(frame) + ", joint '" + m.skeleton().joint(j).name + "': "; };
  for (int j = 0; j < J; ++j) {
    const double* r = rotations + 4 * j;
    const Quat q(r[0], r[1], r[2], r[3]);
    if (!q.coeffs().allFinite() || q.norm() < 1e-9) throw InputError(name, where(j) + "not a rotation (a zero or non-finite quaternion)");
    m.rotation(f, j) = q.normalized();
  }
  if (!translations) return;
  for (int j = 0; j < J; ++j) {
    const Vec3 t(translations[3 * j], translations[3 * j + 1], translations[3 * j + 2]);
    if (!t.allFinite()) throw InputError(name, where(j) + "a translation that is not finite");
    m.translation(f, j) = t;
  }
}

void write_pose(const Motion& m, int f, double* rotations, double* translations) {
  for (int j = 0; j < m.num_joints(); ++j) {
    const Quat& q = m.rotation(f, j);
    double* r = rotations + 4 * j;
    r[0] = q.w(), r[1] = q.x(), r[2] = q.y(), r[3] = q.z();
    if (translations)
      for (int c = 0; c < 3; ++c) translations[3 * j + c] = m.translation(f, j)[c];
  }
}

Motion motion_of_pose_arrays(const std::shared_ptr<const Skeleton>& skeleton, const double* rotations, const double* translations,
                             int frames, double fps, const std::string& name) {
  if (!skeleton) throw InputError(name, "rotations need a skeleton");
  if (frames < 0) throw InputError(name, "a negative frame count (" + std::to_string(frames) + ")");
  Motion m(skeleton, check_fps(fps), frames);
  const size_t J = static_cast<size_t>(skeleton->num_joints());
  for (int f = 0; f < frames; ++f) read_pose(m, f, rotations + 4 * J * f, translations ? translations + 3 * J * f : nullptr, name, f);
  return m;
}

Motion denoise_pose_arrays(const Method& method, const std::shared_ptr<const Skeleton>& skeleton, const double* rotations,
                           const double* translations, int frames, double fps, const ClipDenoiseOptions& options,
                           const std::vector<std::string>& joint_names, const std::string& name) {
  Clip clip(motion_of_pose_arrays(skeleton, rotations, translations, frames, fps, name));
  return denoise_clip(method, clip, joint_names, options, name).motion();
}

}  // namespace mdn
