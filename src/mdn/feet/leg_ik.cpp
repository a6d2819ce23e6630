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

}  // namespace

LegsPinned pin_legs(Motion& m, int f, const FootRig& rig, const std::vector<double>& weight, const std::vector<Vec3>& pin,
                    const Eigen::Ref<const Eigen::RowVectorXd>& now, const std::vector<double>* knee_change, std::vector<double>* asked,
                    const KneeEase* ease) {
  LegsPinned result;
  const Skeleton& s = m.skeleton();
  std::vector<Vec3> wp;
  std::vector<Quat> wr;
  if (asked) asked->assign(rig.legs.size(), 0.0);
  for (int li = 0; li < static_cast<int>(rig.legs.size()); ++li) {
    const Leg& leg = rig.legs[li];
    int ka, kd;
    leg_points(rig, li, &ka, &kd);
    const double wa = ka >= 0 ? weight[ka] : 0, wd = kd >= 0 ? weight[kd] : 0;
    const bool held = wa > 0 || wd > 0, bent = knee_change && std::abs((*knee_change)[li]) > 1e-9;
    if (!held && !bent) continue;
    if (wp.empty()) {
      wp.resize(s.num_joints());
      wr.resize(s.num_joints());
      forward_kinematics(s, m.rotations_of(f), m.translations_of(f), wp.data(), nullptr, wr.data());
    }
    const Vec3 A = wp[leg.ankle], H = wp[leg.hip], K = wp[leg.knee];
    const double l1 = (K - H).norm(), l2 = (A - K).norm();
    const double lo = std::abs(l1 - l2) + 1e-9 * (l1 + l2), hi = (l1 + l2) * (1 - 1e-6);
    const double d_now = (A - H).norm();
    const Vec3 aim_now = kd >= 0 ? Vec3(now.segment<3>(3 * kd).transpose()) : Vec3::Zero();
    const Vec3 own = wa > 0 ? Vec3(pin[ka] - A) : Vec3::Zero();
    const Vec3 toe = wd > 0 ? Vec3(pin[kd] - aim_now) : Vec3::Zero();
    const Vec3 target = A + wa * own + (1 - wa) * wd * toe;
    Vec3 ht = target - H;
    double d = ht.norm();
    const bool clamped = d > hi;
    if (d < 1e-12) continue;
    const Vec3 u = ht / d;
    d = std::clamp(d, lo, hi);
    if (asked) (*asked)[li] = knee_angle(l1, l2, d) - knee_angle(l1, l2, d_now);
    if (ease && !knee_change) {
      // The knee angle that holds the points fully, eased towards full extension, blended from
      // the estimate's by the leg's weight (not by the reach, which bends a straight knee at once).
      const double W = wa + (1 - wa) * wd, soft = ease->soft * (l1 + l2), knee_at = l1 + l2 - soft;
      double full = std::clamp((A + (wa * own + (1 - wa) * wd * toe) / W - H).norm(), lo, hi);
      if (soft > 0 && full > knee_at) full = knee_at + soft * (1 - std::exp(-(full - knee_at) / soft));
      d = std::clamp(leg_reach(l1, l2, (1 - W) * knee_angle(l1, l2, std::clamp(d_now, lo, hi)) + W * knee_angle(l1, l2, full)), lo, hi);
    }
    if (knee_change) d = std::clamp(leg_reach(l1, l2, std::clamp(knee_angle(l1, l2, d_now) + (*knee_change)[li], 0.0, M_PI)), lo, hi);
    Vec3 v = (K - H) - (K - H).dot(u) * u;
    if (v.norm() < 1e-9 * l1) v = u.unitOrthogonal();
    v.normalize();
    const double cos_a = std::clamp((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1.0, 1.0);
    const Vec3 K2 = H + l1 * (cos_a * u + std::sqrt(1 - cos_a * cos_a) * v);
    const Vec3 A2 = H + d * u;
    const Quat R1 = between(K - H, K2 - H);
    const Quat R2 = between(R1 * (A - K), A2 - K2);
    const int hp = s.parent(leg.hip);
    const Quat Wp = hp >= 0 ? wr[hp] : Quat::Identity();
    const Quat Wh = (R1 * wr[leg.hip]).normalized();
    const Quat Wk = (R2 * R1 * wr[leg.knee]).normalized();
    Quat Wa = wr[leg.ankle];
    if (kd >= 0 && wd > 0) {
      const Vec3 rel = aim_now - A;  // the foot's world vector, kept unless aimed
      const Vec3 aim = A2 + rel + wd * (pin[kd] - (A2 + rel));
      Wa = (between(rel, aim - A2) * Wa).normalized();
    }
    m.rotation(f, leg.hip) = (Wp.conjugate() * Wh).normalized();
    m.rotation(f, leg.knee) = (Wh.conjugate() * Wk).normalized();
    m.rotation(f, leg.ankle) = (Wk.conjugate() * Wa).normalized();
    ++result.pinned;
    result.clamped += held && clamped;
  }
  return result;
}

}  // namespace mdn
