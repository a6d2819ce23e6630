#include "mdn/feet/leg_ik.hpp"

#include <algorithm>
#include <cmath>

#include "mdn/core/forward_kinematics.hpp"

namespace mdn {

namespace {

Quat between(const Vec3& from, const Vec3& to) {
  if (from.norm() < 1e-12 || to.norm() < 1e-12) return Quat::Identity();
  return Quat::FromTwoVectors(from, to).normalized();
}

// Leg `li`'s ankle point and aimed point (-1 where absent).
void leg_points(const FootRig& rig, int li, int* ka, int* kd) {
  *ka = *kd = -1;
  const Leg& leg = rig.legs[li];
  for (int k = 0; k < static_cast<int>(rig.points.size()); ++k) {
    if (rig.points[k].leg != li) continue;
    if (rig.points[k].joint == leg.ankle) *ka = k;
    else if (*kd < 0) *kd = k;
  }
}

// The knee's interior angle (pi: straight) at which a leg of bones l1, l2 reaches d from hip to
// ankle, and back.
double knee_angle(double l1, double l2, double d) {
  if (!(l1 > 0 && l2 > 0)) return M_PI;  // a leg without a knee to bend
  return std::acos(std::clamp((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2), -1.0, 1.0));
}

double leg_reach(double l1, double l2, double a) { return std::sqrt(std::max(0.0, l1 * l1 + l2 * l2 - 2 * l1 * l2 * std::cos(a))); }

// How strongly leg li is held: the larger weight of its ankle's point and its aimed point.
double weight_of(const FootRig& rig, int li, const std::vector<double>& weight) {
  int ka, kd;
  leg_points(rig, li, &ka, &kd);
  return std::max(ka >= 0 ? weight[ka] : 0.0, kd >= 0 ? weight[kd] : 0.0);
}

// One leg on one frame, with the world positions and rotations of the frame's joints: its
// geometry and the target its held points set (held false where no point holds it).
struct LegAim {
  int ka = -1, kd = -1;
  double wa = 0, wd = 0;
  bool held = false;
  Vec3 A, H, K, aim_now, correction, target;
  double l1 = 0, l2 = 0, lo = 0, hi = 0, d_now = 0, d = 0;
};

LegAim aim_leg(const FootRig& rig, int li, const std::vector<Vec3>& wp, const std::vector<double>& weight, const std::vector<Vec3>& pin,
               const Eigen::Ref<const Eigen::RowVectorXd>& now) {
  const Leg& leg = rig.legs[li];
  LegAim g;
  leg_points(rig, li, &g.ka, &g.kd);
  g.wa = g.ka >= 0 ? weight[g.ka] : 0, g.wd = g.kd >= 0 ? weight[g.kd] : 0;
  g.held = g.wa > 0 || g.wd > 0;
  g.A = wp[leg.ankle], g.H = wp[leg.hip], g.K = wp[leg.knee];
  g.l1 = (g.K - g.H).norm(), g.l2 = (g.A - g.K).norm();
  g.lo = std::abs(g.l1 - g.l2) + 1e-9 * (g.l1 + g.l2), g.hi = (g.l1 + g.l2) * (1 - 1e-6);
  g.d_now = (g.A - g.H).norm();
  g.aim_now = g.kd >= 0 ? Vec3(now.segment<3>(3 * g.kd).transpose()) : Vec3::Zero();
  const Vec3 own = g.wa > 0 ? Vec3(pin[g.ka] - g.A) : Vec3::Zero();
  const Vec3 toe = g.wd > 0 ? Vec3(pin[g.kd] - g.aim_now) : Vec3::Zero();
  g.correction = g.wa * own + (1 - g.wa) * g.wd * toe;
  g.target = g.A + g.correction;
  g.d = (g.target - g.H).norm();
  return g;
}

// Frame f's points of 3D keypoints.
std::vector<Vec3> points_of(const Keypoints& k, int f) {
  std::vector<Vec3> wp(k.num_points());
  for (int p = 0; p < k.num_points(); ++p) wp[p] = keypoint_at(k, f, p);
  return wp;
}

void pose(const Motion& m, int f, std::vector<Vec3>& wp, std::vector<Quat>& wr) {
  wp.resize(m.num_joints());
  wr.resize(m.num_joints());
  forward_kinematics(m.skeleton(), m.rotations_of(f), m.translations_of(f), wp.data(), nullptr, wr.data());
}

}  // namespace

namespace {

std::vector<double> asked_changes(const FootRig& rig, const std::vector<Vec3>& wp, const std::vector<double>& weight, const std::vector<Vec3>& pin,
                                  const Eigen::Ref<const Eigen::RowVectorXd>& now, std::vector<double>* ankle_per_radian) {
  std::vector<double> asked(rig.legs.size(), 0.0);
  if (ankle_per_radian) ankle_per_radian->assign(rig.legs.size(), 0.0);
  for (int li = 0; li < static_cast<int>(rig.legs.size()); ++li) {
    if (weight_of(rig, li, weight) <= 0) continue;
    const LegAim g = aim_leg(rig, li, wp, weight, pin, now);
    if (!(g.d >= 1e-12)) continue;  // also where a point is missing (NaN)
    const double d = std::clamp(g.d, g.lo, g.hi), bend = knee_angle(g.l1, g.l2, d);
    asked[li] = bend - knee_angle(g.l1, g.l2, g.d_now);
    if (ankle_per_radian) (*ankle_per_radian)[li] = g.l1 * g.l2 * std::sin(bend) / d;  // |d reach / d angle|
  }
  return asked;
}

}  // namespace

std::vector<double> asked_knee_changes(const Motion& m, int f, const FootRig& rig, const std::vector<double>& weight, const std::vector<Vec3>& pin,
                                       const Eigen::Ref<const Eigen::RowVectorXd>& now, std::vector<double>* ankle_per_radian) {
  std::vector<Vec3> wp;
  std::vector<Quat> wr;
  pose(m, f, wp, wr);
  return asked_changes(rig, wp, weight, pin, now, ankle_per_radian);
}

namespace {

// Where one aimed leg goes: the knee and ankle, and the world turns of thigh (R1), shin (R2,
// after R1) and foot (the foot keeps its world orientation unless it aims at a held point).
struct LegSolution {
  Vec3 K2, A2;
  Quat R1, R2, foot;
  bool aimed = false, clamped = false;
  double standoff = 0;  // from the ankle's target to where the ankle goes
};

bool solve_leg(const LegAim& g, const std::vector<Vec3>& pin, const double* knee_change, const KneeEase* ease, LegSolution* out) {
  const Vec3 &A = g.A, &H = g.H, &K = g.K, &aim_now = g.aim_now;
  const double l1 = g.l1, l2 = g.l2, lo = g.lo, hi = g.hi, wd = g.wd;
  if (g.d < 1e-12) return false;
  out->clamped = g.d > hi;
  const Vec3 u = (g.target - H) / g.d;
  double d = std::clamp(g.d, lo, hi);
  if (knee_change || ease) {
    // The knee angle: the estimate's plus the given change, or (a stream's ease) the one that
    // holds the points fully, eased towards full extension, blended from the estimate's by the
    // leg's weight (not by the reach, which bends a straight knee at once).
    const double now_bend = knee_angle(l1, l2, g.d_now);
    double bend = now_bend;
    if (knee_change) {
      bend += *knee_change;
    } else {
      const double W = g.wa + (1 - g.wa) * g.wd, soft = ease->soft * (l1 + l2), knee_at = l1 + l2 - soft;
      double full = std::clamp((A + g.correction / W - H).norm(), lo, hi);
      if (soft > 0 && full > knee_at) full = knee_at + soft * (1 - std::exp(-(full - knee_at) / soft));
      bend = (1 - W) * now_bend + W * knee_angle(l1, l2, full);
    }
    d = std::clamp(leg_reach(l1, l2, std::clamp(bend, 0.0, M_PI)), lo, hi);
  }
  Vec3 v = (K - H) - (K - H).dot(u) * u;
  if (v.norm() < 1e-9 * l1) v = u.unitOrthogonal();
  v.normalize();
  const double cos_a = std::clamp((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1.0, 1.0);
  out->K2 = H + l1 * (cos_a * u + std::sqrt(1 - cos_a * cos_a) * v);
  out->A2 = H + d * u;
  out->standoff = std::abs(g.d - d);
  out->R1 = between(K - H, out->K2 - H);
  out->R2 = between(out->R1 * (A - K), out->A2 - out->K2);
  out->foot = Quat::Identity();
  out->aimed = g.kd >= 0 && wd > 0;
  if (out->aimed) {
    const Vec3 rel = aim_now - A;  // the foot's world vector, kept unless aimed
    const Vec3 aim = out->A2 + rel + wd * (pin[g.kd] - (out->A2 + rel));
    out->foot = between(rel, aim - out->A2);
  }
  return true;
}

// Pins every leg of one frame, `positions()` its world positions (indexed as the rig's joints;
// asked for only when a leg is to be pinned), `apply` writing each solved leg back.
template <class Positions, class Apply>
LegsPinned pin_frame(const FootRig& rig, Positions positions, const std::vector<double>& weight, const std::vector<Vec3>& pin,
                     const Eigen::Ref<const Eigen::RowVectorXd>& now, const std::vector<double>* knee_change, const KneeEase* ease, Apply apply) {
  LegsPinned result;
  for (int li = 0; li < static_cast<int>(rig.legs.size()); ++li) {
    const bool bent = knee_change && std::abs((*knee_change)[li]) > 1e-9;
    if (weight_of(rig, li, weight) <= 0 && !bent) continue;
    const LegAim g = aim_leg(rig, li, positions(), weight, pin, now);
    LegSolution sol;
    if (!solve_leg(g, pin, knee_change ? &(*knee_change)[li] : nullptr, ease, &sol)) continue;
    apply(li, g, sol);
    ++result.pinned;
    result.clamped += g.held && sol.clamped;
    if (g.wa >= 1 || g.wd >= 1) result.shortfall = std::max(result.shortfall, sol.standoff);
  }
  return result;
}

}  // namespace

LegsPinned pin_legs(Motion& m, int f, const FootRig& rig, const std::vector<double>& weight, const std::vector<Vec3>& pin,
                    const Eigen::Ref<const Eigen::RowVectorXd>& now, const std::vector<double>* knee_change, const KneeEase* ease) {
  const Skeleton& s = m.skeleton();
  std::vector<Vec3> wp;
  std::vector<Quat> wr;
  const auto positions = [&]() -> const std::vector<Vec3>& {
    if (wp.empty()) pose(m, f, wp, wr);
    return wp;
  };
  return pin_frame(rig, positions, weight, pin, now, knee_change, ease, [&](int li, const LegAim&, const LegSolution& sol) {
    const Leg& leg = rig.legs[li];
    const int hp = s.parent(leg.hip);
    const Quat Wp = hp >= 0 ? wr[hp] : Quat::Identity();
    const Quat Wh = (sol.R1 * wr[leg.hip]).normalized();
    const Quat Wk = (sol.R2 * sol.R1 * wr[leg.knee]).normalized();
    const Quat Wa = sol.aimed ? (sol.foot * wr[leg.ankle]).normalized() : wr[leg.ankle];
    m.rotation(f, leg.hip) = (Wp.conjugate() * Wh).normalized();
    m.rotation(f, leg.knee) = (Wh.conjugate() * Wk).normalized();
    m.rotation(f, leg.ankle) = (Wk.conjugate() * Wa).normalized();
  });
}

LegsPinned pin_keypoint_legs(Keypoints& k, int f, const FootRig& rig, const std::vector<std::vector<int>>& foot_of_leg,
                             const std::vector<double>& weight, const std::vector<Vec3>& pin, const Eigen::Ref<const Eigen::RowVectorXd>& now,
                             const std::vector<double>* knee_change, const KneeEase* ease) {
  const std::vector<Vec3> wp = points_of(k, f);
  return pin_frame(rig, [&]() -> const std::vector<Vec3>& { return wp; }, weight, pin, now, knee_change, ease, [&](int li, const LegAim& g, const LegSolution& sol) {
    const Leg& leg = rig.legs[li];
    if (!(wp[leg.hip].allFinite() && wp[leg.knee].allFinite() && wp[leg.ankle].allFinite())) return;
    const auto set = [&](int p, const Vec3& x) { std::copy(x.data(), x.data() + 3, k.point(f, p)); };
    set(leg.knee, sol.K2);
    set(leg.ankle, sol.A2);
    for (int p : foot_of_leg[li])
      if (wp[p].allFinite()) set(p, sol.A2 + sol.foot * (wp[p] - g.A));
  });
}

std::vector<double> asked_knee_changes(const Keypoints& k, int f, const FootRig& rig, const std::vector<double>& weight, const std::vector<Vec3>& pin,
                                       const Eigen::Ref<const Eigen::RowVectorXd>& now, std::vector<double>* ankle_per_radian) {
  return asked_changes(rig, points_of(k, f), weight, pin, now, ankle_per_radian);
}

}  // namespace mdn
