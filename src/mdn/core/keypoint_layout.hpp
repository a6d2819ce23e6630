// KeypointLayout: the points a keypoint clip holds, as a pose estimator names them.
// Public header (include/mdn/mdn.hpp).
//
// Contract. A layout has a name ("coco-17", "h36m-17", or "custom"), one name per point (unique,
// non-empty), a dimension (2: image pixels x, y; 3: x, y, z in the producer's units) and an
// optional bone tree given as pairs of point indices (parent, child); a layout without bones is
// valid (renders then draw points only). Built once and validated by the constructor
// (std::invalid_argument naming the first broken rule); immutable afterwards, shared by clips.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mdn {

class KeypointLayout {
 public:
  KeypointLayout(std::string name, std::vector<std::string> point_names, int dims,
                 std::vector<std::pair<int, int>> bones = {});

  const std::string& name() const { return name_; }
  int num_points() const { return static_cast<int>(names_.size()); }
  int dims() const { return dims_; }
  const std::vector<std::string>& point_names() const { return names_; }
  const std::vector<std::pair<int, int>>& bones() const { return bones_; }
  /// Index of the point called `name`, or -1.
  int find(const std::string& name) const;
  /// Same name, points and bones (the dimension may differ: 2D and 3D of one layout).
  bool same_points(const KeypointLayout& other) const;

 private:
  std::string name_;
  std::vector<std::string> names_;
  int dims_;
  std::vector<std::pair<int, int>> bones_;
};

}  // namespace mdn
