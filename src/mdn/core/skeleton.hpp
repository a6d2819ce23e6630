// Skeleton: joint names, parents in depth-first order, rest offsets, channel layout, End Sites.
// Public header (include/mdn/mdn.hpp).
//
// Contract. Joint 0 is the root; parent(j) < j for every other joint (depth-first order, as in a
// BVH HIERARCHY). Offsets are in file units (see `unit_mm`: millimetres per file unit, 0 when the
// unit is unknown). Channels are listed per joint in file order; a joint's rotation is the product
// of its rotation channels in that order, and its position channels replace the matching
// components of its offset in each frame. End Sites are leaf markers with an offset from their
// parent joint; they carry no channels and are not joints.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mdn/core/rotation.hpp"

namespace mdn {

enum class Channel : unsigned char { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

std::string channel_name(Channel c);
std::optional<Channel> parse_channel(const std::string& name);  // case-insensitive
inline bool is_rotation(Channel c) { return c >= Channel::Xrotation; }
inline int channel_axis(Channel c) { return static_cast<int>(c) % 3; }

struct Joint {
  std::string name;
  int parent = -1;
  Vec3 offset = Vec3::Zero();
  std::vector<Channel> channels;
};

struct EndSite {
  int parent = -1;
  Vec3 offset = Vec3::Zero();
};

class Skeleton {
 public:
  Skeleton() = default;
  /// Validates: non-empty, one root, parents precede children, unique names, at most 3 rotation
  /// and 3 position channels per joint with no axis repeated. Throws std::invalid_argument.
  Skeleton(std::vector<Joint> joints, std::vector<EndSite> end_sites, double unit_mm = 0.0);

  int num_joints() const { return static_cast<int>(joints_.size()); }
  int num_channels() const { return num_channels_; }
  const Joint& joint(int j) const { return joints_[j]; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<EndSite>& end_sites() const { return end_sites_; }
  int parent(int j) const { return joints_[j].parent; }
  int channel_offset(int j) const { return channel_offset_[j]; }
  /// Index of the joint called `name`, or -1.
  int find(const std::string& name) const;
  std::vector<int> children(int j) const;

  /// Rotation channels of joint j, in file order, and whether they form a full 3-axis Euler order.
  std::vector<Channel> rotation_channels(int j) const;
  bool has_full_rotation(int j) const;
  EulerOrder euler_order(int j) const;  // requires has_full_rotation(j)

  double unit_mm() const { return unit_mm_; }
  void set_unit_mm(double u) { unit_mm_ = u; }

  /// Extent of the rest pose (joints and End Sites) along its largest axis, in file units, from the
  /// first joint that branches down (a chain of single children above it only places the figure;
  /// a skeleton that never branches is measured whole).
  double rest_height() const;

  /// Same names, parents and channel layout (offsets may differ). Empty string when equal,
  /// otherwise a sentence naming the first difference.
  std::string topology_difference(const Skeleton& other) const;

 private:
  std::vector<Joint> joints_;
  std::vector<EndSite> end_sites_;
  std::vector<int> channel_offset_;
  int num_channels_ = 0;
  double unit_mm_ = 0.0;
};

/// Guess millimetres per file unit from the rest height: metres, centimetres or millimetres for a
/// human-sized figure, 0 (unknown) otherwise.
double guess_unit_mm(double rest_height);

}  // namespace mdn
