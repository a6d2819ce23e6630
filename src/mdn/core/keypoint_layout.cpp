#include "mdn/core/keypoint_layout.hpp"

#include <set>
#include <stdexcept>

namespace mdn {

KeypointLayout::KeypointLayout(std::string name, std::vector<std::string> point_names, int dims, std::vector<std::pair<int, int>> bones)
    : name_(std::move(name)), names_(std::move(point_names)), dims_(dims), bones_(std::move(bones)) {
  const std::string where = "keypoint layout '" + name_ + "': ";
  if (name_.empty()) throw std::invalid_argument("keypoint layout: empty name");
  if (names_.empty()) throw std::invalid_argument(where + "no points");
  if (dims_ != 2 && dims_ != 3) throw std::invalid_argument(where + "points must be 2D or 3D, not " + std::to_string(dims_) + "D");
  std::set<std::string> seen;
  for (const auto& n : names_) {
    if (n.empty()) throw std::invalid_argument(where + "a point has an empty name");
    if (!seen.insert(n).second) throw std::invalid_argument(where + "two points are called '" + n + "'");
  }
  std::set<std::pair<int, int>> edges;
  for (const auto& [a, b] : bones_) {
    if (a < 0 || b < 0 || a >= num_points() || b >= num_points())
      throw std::invalid_argument(where + "bone (" + std::to_string(a) + ", " + std::to_string(b) + ") names a point outside 0.." +
                                  std::to_string(num_points() - 1));
    if (a == b) throw std::invalid_argument(where + "bone from point '" + names_[a] + "' to itself");
    if (!edges.insert({std::min(a, b), std::max(a, b)}).second)
      throw std::invalid_argument(where + "bone '" + names_[a] + "'-'" + names_[b] + "' is listed twice");
  }
}

int KeypointLayout::find(const std::string& name) const {
  for (int k = 0; k < num_points(); ++k)
    if (names_[k] == name) return k;
  return -1;
}

bool KeypointLayout::same_points(const KeypointLayout& o) const { return name_ == o.name_ && names_ == o.names_ && bones_ == o.bones_; }

}  // namespace mdn
