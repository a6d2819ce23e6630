#include "mdn/core/skeleton.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <unordered_set>

namespace mdn {

std::string channel_name(Channel c) {
  static const char* names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  return names[static_cast<int>(c)];
}

std::optional<Channel> parse_channel(const std::string& name) {
  std::string low;
  for (char c : name) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const char* names[] = {"xposition", "yposition", "zposition", "xrotation", "yrotation", "zrotation"};
  for (int i = 0; i < 6; ++i)
    if (low == names[i]) return static_cast<Channel>(i);
  return std::nullopt;
}

Skeleton::Skeleton(std::vector<Joint> joints, std::vector<EndSite> end_sites, double unit_mm)
    : joints_(std::move(joints)), end_sites_(std::move(end_sites)), unit_mm_(unit_mm) {
  if (joints_.empty()) throw std::invalid_argument("skeleton has no joints");
  std::unordered_set<std::string> names;
  channel_offset_.resize(joints_.size());
  for (size_t j = 0; j < joints_.size(); ++j) {
    const Joint& jt = joints_[j];
    if (j == 0 && jt.parent != -1) throw std::invalid_argument("joint 0 must be the root");
    if (j > 0 && (jt.parent < 0 || jt.parent >= static_cast<int>(j)))
      throw std::invalid_argument("joint '" + jt.name + "' does not follow its parent (not depth-first or a second root)");
    if (!names.insert(jt.name).second) throw std::invalid_argument("joint name '" + jt.name + "' appears twice");
    bool seen[6] = {};
    for (Channel c : jt.channels) {
      if (seen[static_cast<int>(c)]) throw std::invalid_argument("joint '" + jt.name + "' repeats channel " + channel_name(c));
      seen[static_cast<int>(c)] = true;
    }
    if (!jt.offset.allFinite()) throw std::invalid_argument("joint '" + jt.name + "' has a non-finite offset");
    channel_offset_[j] = num_channels_;
    num_channels_ += static_cast<int>(jt.channels.size());
  }
  for (const EndSite& e : end_sites_) {
    if (e.parent < 0 || e.parent >= static_cast<int>(joints_.size())) throw std::invalid_argument("End Site without a joint");
    if (!e.offset.allFinite()) throw std::invalid_argument("End Site of '" + joints_[e.parent].name + "' has a non-finite offset");
  }
}

int Skeleton::find(const std::string& name) const {
  for (size_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].name == name) return static_cast<int>(j);
  return -1;
}

std::vector<int> Skeleton::children(int j) const {
  std::vector<int> out;
  for (int k = j + 1; k < num_joints(); ++k)
    if (joints_[k].parent == j) out.push_back(k);
  return out;
}

std::vector<Channel> Skeleton::rotation_channels(int j) const {
  std::vector<Channel> out;
  for (Channel c : joints_[j].channels)
    if (is_rotation(c)) out.push_back(c);
  return out;
}

bool Skeleton::has_full_rotation(int j) const { return rotation_channels(j).size() == 3; }

EulerOrder Skeleton::euler_order(int j) const {
  auto rc = rotation_channels(j);
  if (rc.size() != 3) throw std::logic_error("joint '" + joints_[j].name + "' has no 3-axis rotation");
  return {static_cast<Axis>(channel_axis(rc[0])), static_cast<Axis>(channel_axis(rc[1])),
          static_cast<Axis>(channel_axis(rc[2]))};
}

double Skeleton::rest_height() const {
  // The figure starts at the first joint that branches: the offsets of a chain above it (a
  // ground-level root over the hips, as Bandai's joint_Root over Hips) place the figure, they do
  // not size it.
  int body = 0;
  for (std::vector<int> kids = children(0); kids.size() == 1; kids = children(body)) body = kids.front();
  if (children(body).empty()) body = 0;  // a chain that never branches: all of it is the figure
  std::vector<Vec3> world(joints_.size(), Vec3::Zero());
  std::vector<bool> inside(joints_.size(), false);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  auto grow = [&](const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (size_t j = 0; j < joints_.size(); ++j) {
    if (static_cast<int>(j) == body) {
      inside[j] = true;
    } else if (joints_[j].parent >= 0 && inside[joints_[j].parent]) {
      inside[j] = true;
      world[j] = world[joints_[j].parent] + joints_[j].offset;
    }
    if (inside[j]) grow(world[j]);
  }
  for (const EndSite& e : end_sites_)
    if (inside[e.parent]) grow(world[e.parent] + e.offset);
  return (hi - lo).maxCoeff();
}

std::string Skeleton::topology_difference(const Skeleton& other) const {
  if (num_joints() != other.num_joints())
    return "it has " + std::to_string(other.num_joints()) + " joints, expected " + std::to_string(num_joints());
  for (int j = 0; j < num_joints(); ++j) {
    const Joint &a = joints_[j], &b = other.joints_[j];
    if (a.name != b.name) return "joint " + std::to_string(j) + " is '" + b.name + "', expected '" + a.name + "'";
    if (a.parent != b.parent) return "joint '" + a.name + "' has a different parent";
    if (rotation_channels(j) != other.rotation_channels(j)) return "joint '" + a.name + "' has different rotation channels";
  }
  return "";
}

double guess_unit_mm(double h) {
  if (h >= 0.5 && h <= 3.0) return 1000.0;     // metres
  if (h >= 50.0 && h <= 300.0) return 10.0;    // centimetres
  if (h >= 500.0 && h <= 3000.0) return 1.0;   // millimetres
  return 0.0;
}

}  // namespace mdn
