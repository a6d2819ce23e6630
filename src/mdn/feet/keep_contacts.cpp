#include "mdn/feet/keep_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mdn/feet/leg_ik.hpp"

namespace mdn {

namespace {

struct PinTrack {
  std::vector<double> weight;  // per frame, 0..1
  std::vector<Vec3> pin;       // per frame (file units), where weight > 0
};

PinTrack pin_track(const FootContacts& c, int k, const Eigen::MatrixXd& pos, double unit, int blend) {
  const int T = c.frames;
  PinTrack t;
  t.weight.assign(T, 0.0);
  t.pin.assign(T, Vec3::Zero());
  for (const auto& [a, b] : contact_runs(c, k)) {
    Vec3 mean = Vec3::Zero();
    for (int f = a; f < b; ++f) mean += pos.block<1, 3>(f, 3 * k).transpose();
    mean /= (b - a) * unit;
    for (int f = std::max(0, a - blend); f < std::min(T, b + blend); ++f) {
      const int d = f < a ? a - f : f >= b ? f - b + 1 : 0;
      const double w = d == 0 ? 1.0 : smoothstep(1.0 - static_cast<double>(d) / (blend + 1));
      if (w > t.weight[f]) t.weight[f] = w, t.pin[f] = mean;
    }
  }
  return t;
}

}  // namespace

Motion keep_contacts(const Motion& est, const FootRig& rig, const FootContacts& c, double blend_s, KeepContactsReport* report) {
  if (rig.empty()) return est;
  if (c.frames != est.num_frames() || c.points() != static_cast<int>(rig.points.size()))
    throw std::invalid_argument("keep_contacts: contacts do not match the motion's frames or foot points");
  const Skeleton& s = est.skeleton();
  const double unit = s.unit_mm() > 0 ? s.unit_mm() : 1.0;
  const int T = est.num_frames();
  const int blend = std::max(1, static_cast<int>(std::lround(blend_s * est.fps())));
  const Eigen::MatrixXd pos = foot_point_positions_mm(est, rig);
  std::vector<PinTrack> pins;
  for (int k = 0; k < c.points(); ++k) pins.push_back(pin_track(c, k, pos, unit, blend));
  Motion out = est;
  KeepContactsReport rep;
  std::vector<double> weight(c.points());
  std::vector<Vec3> pin(c.points());
  for (int f = 0; f < T; ++f) {
    for (int k = 0; k < c.points(); ++k) weight[k] = pins[k].weight[f], pin[k] = pins[k].pin[f];
    const LegsPinned r = pin_legs(out, f, rig, weight, pin, pos.row(f) / unit);
    rep.frames_pinned += r.pinned;
    rep.unreachable += r.clamped;
  }
  if (report) *report = rep;
  return out;
}

}  // namespace mdn
