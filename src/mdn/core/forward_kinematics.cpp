#include "mdn/core/forward_kinematics.hpp"

namespace mdn {

void forward_kinematics(const Skeleton& skeleton, const Quat* rotations, const Vec3* translations,
                        Vec3* joint_positions, Vec3* end_site_positions, Quat* world_rotations) {
  const int J = skeleton.num_joints();
  std::vector<Quat> local_world;
  Quat* wr = world_rotations;
  if (!wr) {
    local_world.resize(J);
    wr = local_world.data();
  }
  for (int j = 0; j < J; ++j) {
    const int p = skeleton.parent(j);
    if (p < 0) {
      joint_positions[j] = translations[j];
      wr[j] = rotations[j];
    } else {
      joint_positions[j] = joint_positions[p] + wr[p] * translations[j];
      wr[j] = wr[p] * rotations[j];
    }
  }
  if (end_site_positions) {
    const auto& es = skeleton.end_sites();
    for (size_t e = 0; e < es.size(); ++e)
      end_site_positions[e] = joint_positions[es[e].parent] + wr[es[e].parent] * es[e].offset;
  }
}

Eigen::MatrixX3d joint_positions(const Motion& m) {
  const int J = m.num_joints();
  Eigen::MatrixX3d out(static_cast<Eigen::Index>(m.num_frames()) * J, 3);
  std::vector<Vec3> pos(J);
  for (int f = 0; f < m.num_frames(); ++f) {
    forward_kinematics(m.skeleton(), m.rotations_of(f), m.translations_of(f), pos.data());
    for (int j = 0; j < J; ++j) out.row(static_cast<Eigen::Index>(f) * J + j) = pos[j].transpose();
  }
  return out;
}

}  // namespace mdn
