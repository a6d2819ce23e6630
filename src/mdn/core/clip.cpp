#include "mdn/core/clip.hpp"

#include <stdexcept>

namespace mdn {

ClipDescription Clip::description() const {
  return std::visit([](const auto& c) { return c.description(); }, value_);
}
int Clip::num_frames() const {
  return std::visit([](const auto& c) { return c.num_frames(); }, value_);
}
double Clip::fps() const {
  return std::visit([](const auto& c) { return c.fps(); }, value_);
}

const Motion& Clip::motion() const {
  if (const auto* m = std::get_if<Motion>(&value_)) return *m;
  throw std::logic_error("this clip holds keypoints, not rotations");
}
Motion& Clip::motion() { return const_cast<Motion&>(static_cast<const Clip&>(*this).motion()); }

const Keypoints& Clip::keypoints() const {
  if (const auto* k = std::get_if<Keypoints>(&value_)) return *k;
  throw std::logic_error("this clip holds rotations, not keypoints");
}
Keypoints& Clip::keypoints() { return const_cast<Keypoints&>(static_cast<const Clip&>(*this).keypoints()); }

Clip Clip::slice(int begin, int end) const {
  return std::visit([&](const auto& c) { return Clip(c.slice(begin, end)); }, value_);
}

}  // namespace mdn
