#include "mdn/data/pose_space.hpp"

#include "mdn/data/pose_vector.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"

namespace mdn {

void PoseSpace::write_json(nlohmann::json& s) const {
  s["skeleton"] = skeleton_to_json(skeleton);
  s["body_joints"] = joint_names(skeleton, body_joints);
  nlohmann::json fixed = nlohmann::json::array();
  for (const auto& q : fixed_rotations) fixed.push_back({q.w(), q.x(), q.y(), q.z()});
  s["fixed_rotations"] = fixed;
  s["fps"] = fps;
}

PoseSpace PoseSpace::from_json(const nlohmann::json& s, const std::string& where) {
  PoseSpace p;
  try {
    p.skeleton = skeleton_from_json(s.at("skeleton"), where);
    p.body_joints = joints_by_name(p.skeleton, s.at("body_joints").get<std::vector<std::string>>(), where + ": its skeleton");
    for (const auto& q : s.at("fixed_rotations")) p.fixed_rotations.push_back(Quat(q.at(0), q.at(1), q.at(2), q.at(3)).normalized());
    if (static_cast<int>(p.fixed_rotations.size()) != p.skeleton.num_joints()) throw InputError(where, "fixed_rotations does not list every joint");
    p.fps = s.at("fps").get<double>();
    if (!(p.fps > 0)) throw InputError(where, "fps must be positive");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("bad model sidecar: ") + e.what());
  }
  return p;
}

std::vector<std::string> PoseSpace::body_joint_names() const { return joint_names(skeleton, body_joints); }

std::vector<int> PoseSpace::match_clip(const Skeleton& clip, const std::string& name) const {
  std::vector<int> out;
  for (int j : body_joints) {
    const std::string& jn = skeleton.joint(j).name;
    const int c = clip.find(jn);
    if (c < 0) throw InputError(name, "skeleton does not match the model: it has no joint '" + jn + "'");
    const int mp = skeleton.parent(j), cp = clip.parent(c);
    const std::string mpn = mp < 0 ? "" : skeleton.joint(mp).name, cpn = cp < 0 ? "" : clip.joint(cp).name;
    if (mpn != cpn)
      throw InputError(name, "skeleton does not match the model: joint '" + jn + "' has parent '" + cpn + "', the model's has '" + mpn + "'");
    if (!clip.has_full_rotation(c)) throw InputError(name, "skeleton does not match the model: joint '" + jn + "' has no three rotation channels");
    const Vec3 a = skeleton.joint(j).offset * skeleton.unit_mm(), b = clip.joint(c).offset * clip.unit_mm();
    if (skeleton.unit_mm() > 0 && clip.unit_mm() > 0 && (a - b).norm() > 0.25 * a.norm() + 1.0)
      throw InputError(name, "skeleton does not match the model: joint '" + jn + "' has a different offset");
    out.push_back(c);
  }
  return out;
}

}  // namespace mdn
