#include "mdn/feet/keep_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mdn/feet/foot_metrics.hpp"
#include "mdn/feet/leg_ik.hpp"
#include "mdn/util/pentadiagonal.hpp"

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

// Knee angle changes (frames x legs), smoothed over time: the least squares of
// sum_f u_f (x_f - change_f)^2 + mu sum_f (x_{f-1} - 2 x_f + x_{f+1})^2, where u is 1 except on
// frames where a point of the leg is fully held. There u_f (x_f - change_f)^2 is the held ankle's
// miss in mm squared (u_f the square of `ankle_mm_per_radian`, at least 1), so that a held foot
// stays on its pin while a nearly straight knee, which moves the ankle little per radian, is
// smoothed like a free one.
Eigen::MatrixXd smooth_knee_changes(const Eigen::MatrixXd& change, const std::vector<std::vector<std::uint8_t>>& held,
                                    const Eigen::MatrixXd& ankle_mm_per_radian, double mu) {
  const int T = static_cast<int>(change.rows());
  Eigen::MatrixXd out = change;
  if (T < 3 || mu <= 0) return out;
  PentadiagonalWork work;
  for (int l = 0; l < change.cols(); ++l) {
    if (change.col(l).cwiseAbs().maxCoeff() == 0) continue;
    // mu D^T D, D the second difference (rows 1..T-2), plus diag(u).
    std::vector<double> d(T, 0.0), e(T - 1, 0.0), f(T - 2, 0.0), rhs(T);
    for (int r = 1; r + 1 < T; ++r) {
      d[r - 1] += mu, d[r] += 4 * mu, d[r + 1] += mu;
      e[r - 1] -= 2 * mu, e[r] -= 2 * mu;
      f[r - 1] += mu;
    }
    for (int t = 0; t < T; ++t) {
      const double u = held[l][t] ? std::max(1.0, ankle_mm_per_radian(t, l) * ankle_mm_per_radian(t, l)) : 1.0;
      d[t] += u;
      rhs[t] = u * change(t, l);
    }
    solve_pentadiagonal(d, e, f, rhs, work);
    for (int t = 0; t < T; ++t) out(t, l) = rhs[t];
  }
  return out;
}

// The pins of either kind of clip: `pos` its foot points (mm), `unit` mm per unit of the clip,
// `asked(f, weight, pin, now, ankle_per_radian)` the knee changes frame f's targets ask for (and
// how far each ankle moves per radian, file units), `pin(out, f, weight,
// pin, now, knee)` one frame pinned, `positions(out)` the result's foot points (mm).
template <class Clip, class Asked, class PinFrame, class Positions>
Clip pinned(const Clip& est, int T, double fps, const FootRig& rig, const FootContacts& c, const Eigen::MatrixXd& pos, double unit, double blend_s,
            KeepContactsReport* report, double knee_smooth_s, Asked asked, PinFrame pin_frame, Positions positions) {
  const int blend = std::max(1, static_cast<int>(std::lround(blend_s * fps)));
  std::vector<PinTrack> pins;
  for (int k = 0; k < c.points(); ++k) pins.push_back(pin_track(c, k, pos, unit, blend));
  std::vector<double> weight(c.points());
  std::vector<Vec3> pin(c.points());
  const auto pins_of = [&](int f) {
    for (int k = 0; k < c.points(); ++k) weight[k] = pins[k].weight[f], pin[k] = pins[k].pin[f];
  };
  // The knee's angle changes fastest where the leg is nearly straight, as at a heel strike: the
  // change each frame's IK asks for is smoothed over time, except where a foot is fully held.
  const int L = static_cast<int>(rig.legs.size());
  const auto any_weight = [&](int f) {
    for (const PinTrack& p : pins)
      if (p.weight[f] > 0) return true;
    return false;
  };
  Eigen::MatrixXd change = Eigen::MatrixXd::Zero(T, L), ankle_mm_per_radian = Eigen::MatrixXd::Zero(T, L);
  std::vector<double> per_radian;
  std::vector<std::vector<std::uint8_t>> held(L, std::vector<std::uint8_t>(T, 0));
  for (int f = 0; f < T; ++f) {
    if (!any_weight(f)) continue;
    pins_of(f);
    const std::vector<double> a = asked(f, weight, pin, Eigen::RowVectorXd(pos.row(f) / unit), &per_radian);
    for (int l = 0; l < L; ++l) change(f, l) = a[l], ankle_mm_per_radian(f, l) = per_radian[l] * unit;
  }
  for (int k = 0; k < c.points(); ++k)
    for (int f = 0; f < T; ++f) held[rig.points[k].leg][f] |= pins[k].weight[f] >= 1;
  const Eigen::MatrixXd smooth = smooth_knee_changes(change, held, ankle_mm_per_radian, std::pow(knee_smooth_s * fps, 4));
  Clip out = est;
  KeepContactsReport rep;
  std::vector<double> knee(L);
  for (int f = 0; f < T; ++f) {
    if (!any_weight(f) && smooth.row(f).cwiseAbs().maxCoeff() <= 1e-9) continue;
    pins_of(f);
    for (int l = 0; l < L; ++l) knee[l] = smooth(f, l);
    const LegsPinned r = pin_frame(out, f, weight, pin, Eigen::RowVectorXd(pos.row(f) / unit), &knee);
    rep.frames_pinned += r.pinned;
    rep.unreachable += r.clamped;
    rep.held_short += r.shortfall * unit > 1.0;
    rep.max_shortfall_mm = std::max(rep.max_shortfall_mm, r.shortfall * unit);
  }
  if (report) {
    rep.points = c.points();
    rep.point_frames = static_cast<long>(c.points()) * T;
    for (const auto& on : c.on)
      for (std::uint8_t x : on) rep.contact_frames += x;
    rep.skate_before_mm = measure_feet(pos, c, pos, fps).skate_mm;
    rep.skate_after_mm = measure_feet(pos, c, positions(out), fps).skate_mm;
    *report = rep;
  }
  return out;
}

void check_contacts(const FootContacts& c, int frames, const FootRig& rig) {
  if (c.frames != frames || c.points() != static_cast<int>(rig.points.size()))
    throw std::invalid_argument("keep_contacts: contacts do not match the clip's frames or foot points");
}

}  // namespace

Motion keep_contacts(const Motion& est, const FootRig& rig, const FootContacts& c, double blend_s, KeepContactsReport* report,
                     double knee_smooth_s) {
  if (rig.empty()) return est;
  check_contacts(c, est.num_frames(), rig);
  const double unit = est.skeleton().unit_mm() > 0 ? est.skeleton().unit_mm() : 1.0;
  return pinned(
      est, est.num_frames(), est.fps(), rig, c, foot_point_positions_mm(est, rig), unit, blend_s, report, knee_smooth_s,
      [&](int f, const std::vector<double>& w, const std::vector<Vec3>& p, const Eigen::RowVectorXd& now, std::vector<double>* per_radian) {
        return asked_knee_changes(est, f, rig, w, p, now, per_radian);
      },
      [&](Motion& out, int f, const std::vector<double>& w, const std::vector<Vec3>& p, const Eigen::RowVectorXd& now, const std::vector<double>* knee) {
        return pin_legs(out, f, rig, w, p, now, knee);
      },
      [&](const Motion& out) { return foot_point_positions_mm(out, rig); });
}

Keypoints keep_contacts(const Keypoints& est, const FootRig& rig, const FootContacts& c, double unit_mm, double blend_s, KeepContactsReport* report,
                        double knee_smooth_s) {
  if (rig.empty()) return est;
  if (est.dims() != 3) throw std::invalid_argument("keep_contacts: keypoints must be 3D");
  check_contacts(c, est.num_frames(), rig);
  const std::vector<std::vector<int>> foot_of_leg = feet_of_legs(est.layout(), rig);
  return pinned(
      est, est.num_frames(), est.fps(), rig, c, foot_point_positions(est, rig) * unit_mm, unit_mm, blend_s, report, knee_smooth_s,
      [&](int f, const std::vector<double>& w, const std::vector<Vec3>& p, const Eigen::RowVectorXd& now, std::vector<double>* per_radian) {
        return asked_knee_changes(est, f, rig, w, p, now, per_radian);
      },
      [&](Keypoints& out, int f, const std::vector<double>& w, const std::vector<Vec3>& p, const Eigen::RowVectorXd& now, const std::vector<double>* knee) {
        return pin_keypoint_legs(out, f, rig, foot_of_leg, w, p, now, knee);
      },
      [&](const Keypoints& out) { return Eigen::MatrixXd(foot_point_positions(out, rig) * unit_mm); });
}

}  // namespace mdn
