#include "mdn/denoise/requirements.hpp"

#include <algorithm>
#include <sstream>

#include "mdn/core/skeleton.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

bool MethodRequirements::accepts(ClipKind k) const { return std::find(kinds.begin(), kinds.end(), k) != kinds.end(); }

std::string MethodRequirements::check(const ClipDescription& d) const {
  if (!accepts(d.kind)) {
    std::string takes;
    for (const ClipKind k : kinds) takes += (takes.empty() ? "" : " or ") + clip_kind_name(k);
    return "the method does not take " + clip_kind_name(d.kind) + (takes.empty() ? "" : " (it takes " + takes + ")");
  }
  if (d.kind == ClipKind::Rotations && d.skeleton)
    for (const auto& name : joints) {
      const int j = d.skeleton->find(name);
      if (j < 0) return "skeleton does not match the model: it has no joint '" + name + "'";
      if (!d.skeleton->has_full_rotation(j)) return "joint '" + name + "' has no three rotation channels";
    }
  const double rate = run_fps(d.fps);
  if (min_fps > 0 && !(rate > min_fps)) {
    std::ostringstream s;
    s << (min_fps_reason.empty() ? "the method needs more than " + std::to_string(min_fps) + " fps" : min_fps_reason) << " (the clip runs at "
      << rate << " fps)";
    return s.str();
  }
  return {};
}

void MethodRequirements::require(const ClipDescription& d, const std::string& clip_name) const {
  const std::string why = check(d);
  if (!why.empty()) throw InputError(clip_name, why);
}

}  // namespace mdn
