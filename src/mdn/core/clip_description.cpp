#include "mdn/core/clip_description.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mdn/core/keypoint_layout.hpp"
#include "mdn/core/skeleton.hpp"

namespace mdn {

std::string clip_kind_name(ClipKind k) { return k == ClipKind::Rotations ? "rotations" : "keypoints"; }

int ClipDescription::items() const {
  if (kind == ClipKind::Rotations) return skeleton ? skeleton->num_joints() : 0;
  return layout ? layout->num_points() : 0;
}

std::string ClipDescription::summary() const {
  std::ostringstream s;
  if (kind == ClipKind::Rotations)
    s << "rotations on a " << items() << "-joint skeleton";
  else
    s << (layout ? std::to_string(layout->dims()) + "D " : "") << "keypoints in " << (layout ? layout->name() : "no layout") << " ("
      << items() << " points" << (confidence ? ", with confidence" : "") << ")";
  s << " at " << fps << " fps";
  return s.str();
}

bool same_fps(double a, double b) { return std::abs(a - b) <= 1e-5 * std::max(std::abs(a), std::abs(b)); }

double check_fps(double fps, const std::string& what) {
  if (!std::isfinite(fps) || !(fps > 0)) {
    std::ostringstream s;
    s << what << " must be a positive number of frames per second, found " << fps;
    throw std::invalid_argument(s.str());
  }
  return fps;
}

}  // namespace mdn
