#include "mdn/feet/foot_rig.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

namespace {

bool foot_like(const std::string& name) {
  std::string s(name);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* w : {"foot", "ankle", "toe", "ball", "heel"})
    if (s.find(w) != std::string::npos) return true;
  return false;
}

int depth(const Skeleton& s, int j) {
  int d = 0;
  while (s.parent(j) >= 0) j = s.parent(j), ++d;
  return d;
}

// The End Site at the end of joint j, or -1.
int end_site_of(const Skeleton& s, int j) {
  for (size_t e = 0; e < s.end_sites().size(); ++e)
    if (s.end_sites()[e].parent == j) return static_cast<int>(e);
  return -1;
}

bool leg_of_ankle(const Skeleton& s, int ankle, Leg* leg) {
  const int knee = s.parent(ankle);
  if (knee < 0 || s.parent(knee) < 0) return false;
  if (s.joint(ankle).offset.norm() <= 0 || s.joint(knee).offset.norm() <= 0) return false;
  leg->hip = s.parent(knee);
  leg->knee = knee;
  leg->ankle = ankle;
  leg->toe = -1;
  for (int c : s.children(ankle))
    if (foot_like(s.joint(c).name)) {
      leg->toe = c;
      break;
    }
  leg->tip = end_site_of(s, leg->toe >= 0 ? leg->toe : ankle);
  return true;
}

std::vector<int> ankles_by_tree(const Skeleton& s) {
  std::vector<Quat> rot(s.num_joints(), Quat::Identity());
  std::vector<Vec3> tr(s.num_joints());
  for (int j = 0; j < s.num_joints(); ++j) tr[j] = s.joint(j).offset;
  std::vector<Vec3> pos(s.num_joints());
  forward_kinematics(s, rot.data(), tr.data(), pos.data());
  std::vector<int> leaves;
  for (int j = 1; j < s.num_joints(); ++j)
    if (s.children(j).empty() && depth(s, j) >= 3) leaves.push_back(j);
  std::sort(leaves.begin(), leaves.end(), [&](int a, int b) { return pos[a].y() < pos[b].y(); });
  if (leaves.size() > 2) leaves.resize(2);
  std::sort(leaves.begin(), leaves.end());
  return leaves;
}

}  // namespace

FootRig find_foot_rig(const Skeleton& s, const std::vector<std::string>& names, const std::string& file) {
  std::vector<int> ankles;
  if (!names.empty()) {
    for (const auto& n : names) {
      const int j = s.find(n);
      if (j < 0) throw InputError(file, "has no joint '" + n + "' (--ankles)");
      ankles.push_back(j);
    }
  } else {
    for (int j = 1; j < s.num_joints(); ++j)
      if (foot_like(s.joint(j).name) && !foot_like(s.joint(s.parent(j)).name)) ankles.push_back(j);
    if (ankles.empty()) ankles = ankles_by_tree(s);
  }
  FootRig rig;
  for (int a : ankles) {
    Leg leg;
    if (!leg_of_ankle(s, a, &leg)) {
      if (!names.empty()) throw InputError(file, "joint '" + s.joint(a).name + "' has no knee and hip above it with bones of non-zero length (--ankles)");
      continue;
    }
    const int li = static_cast<int>(rig.legs.size());
    rig.legs.push_back(leg);
    rig.points.push_back({li, leg.ankle, -1, s.joint(leg.ankle).name});
    if (leg.toe >= 0) rig.points.push_back({li, leg.toe, -1, s.joint(leg.toe).name});
    if (leg.tip >= 0) rig.points.push_back({li, -1, leg.tip, s.joint(leg.toe >= 0 ? leg.toe : leg.ankle).name + " tip"});
  }
  return rig;
}

FootRig legs_to_pin(const Skeleton& s, const std::vector<std::string>& ankles, const std::string& file) {
  FootRig rig = find_foot_rig(s, ankles, file);
  if (rig.empty()) throw InputError(file, "--keep-contacts: no legs found (no joint named like a foot or ankle); name the ankles with --ankles");
  return rig;
}

namespace {

// The world axis nearest to the mean direction from the ankles to the hips; `at(f, j)` is point
// or joint j on frame f, a non-finite value where it is missing.
template <class At>
UpAxis up_axis_of(const FootRig& rig, int frames, At at) {
  UpAxis up;
  Vec3 sum = Vec3::Zero();
  for (int f = 0; f < frames; ++f)
    for (const Leg& l : rig.legs) {
      const Vec3 d = at(f, l.hip) - at(f, l.ankle);
      if (d.allFinite() && d.norm() > 0) sum += d / d.norm();
    }
  if (sum.norm() <= 0) return up;
  Eigen::Index axis = 1;
  sum.cwiseAbs().maxCoeff(&axis);
  up.axis = static_cast<int>(axis);
  up.sign = sum[axis] < 0 ? -1.0 : 1.0;
  return up;
}

}  // namespace

UpAxis find_up_axis(const Motion& m, const FootRig& rig) {
  if (rig.empty() || m.num_frames() == 0) return UpAxis{};
  const Eigen::MatrixX3d p = joint_positions(m);
  const int J = m.num_joints();
  return up_axis_of(rig, m.num_frames(), [&](int f, int j) { return Vec3(p.row(f * J + j).transpose()); });
}

UpAxis find_up_axis(const Keypoints& k, const FootRig& rig) {
  if (rig.empty() || k.num_frames() == 0 || k.dims() != 3) return UpAxis{};
  return up_axis_of(rig, k.num_frames(), [&](int f, int j) { return keypoint_at(k, f, j); });
}

FootRig find_foot_rig(const KeypointLayout& layout) {
  const int P = layout.num_points();
  std::vector<int> parent(P, -1);
  for (const auto& [a, b] : layout.bones())
    if (b >= 0 && b < P && parent[b] < 0) parent[b] = a;
  const auto& names = layout.point_names();
  FootRig rig;
  for (int a = 0; a < P; ++a) {
    if (!foot_like(names[a]) || (parent[a] >= 0 && foot_like(names[parent[a]]))) continue;
    const int knee = parent[a], hip = knee >= 0 ? parent[knee] : -1;
    if (hip < 0) continue;
    Leg leg;
    leg.hip = hip, leg.knee = knee, leg.ankle = a;
    for (const auto& [x, y] : layout.bones())
      if (x == a && foot_like(names[y])) {
        leg.toe = y;
        break;
      }
    const int li = static_cast<int>(rig.legs.size());
    rig.legs.push_back(leg);
    rig.points.push_back({li, a, -1, names[a]});
    if (leg.toe >= 0) rig.points.push_back({li, leg.toe, -1, names[leg.toe]});
  }
  return rig;
}

double keypoint_unit_mm(const Keypoints& k, const FootRig& rig) {
  std::vector<double> len;
  if (k.dims() == 3)
    for (int f = 0; f < k.num_frames(); f += std::max(1, k.num_frames() / 100))
      for (const Leg& l : rig.legs) {
        const double d = (keypoint_at(k, f, l.knee) - keypoint_at(k, f, l.hip)).norm() + (keypoint_at(k, f, l.ankle) - keypoint_at(k, f, l.knee)).norm();
        if (std::isfinite(d)) len.push_back(d);
      }
  if (len.empty()) return 1.0;
  std::nth_element(len.begin(), len.begin() + static_cast<long>(len.size() / 2), len.end());
  const double median = len[len.size() / 2];
  return median < 5 ? 1000.0 : median < 300 ? 10.0 : 1.0;
}

FootRig keypoint_legs_to_pin(const KeypointLayout& layout, const std::string& file) {
  if (layout.dims() != 3) throw InputError(file, "--keep-contacts needs 3D keypoints: 2D points have no ground to pin the feet on");
  FootRig rig = find_foot_rig(layout);
  if (rig.empty()) throw InputError(file, "--keep-contacts: the layout " + layout.name() + " has no legs (points named like hip, knee and ankle)");
  return rig;
}

std::vector<std::vector<int>> feet_of_legs(const KeypointLayout& layout, const FootRig& rig) {
  std::vector<std::vector<int>> feet;
  for (const Leg& leg : rig.legs) {
    std::vector<int> out, stack = {leg.ankle};
    std::vector<char> seen(layout.num_points(), 0);
    seen[leg.ankle] = 1;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      for (const auto& [a, b] : layout.bones())
        if (a == p && !seen[b]) seen[b] = 1, out.push_back(b), stack.push_back(b);
    }
    feet.push_back(std::move(out));
  }
  return feet;
}

Eigen::MatrixXd foot_point_positions(const Keypoints& k, const FootRig& rig) {
  Eigen::MatrixXd out(k.num_frames(), 3 * static_cast<Eigen::Index>(rig.points.size()));
  for (int f = 0; f < k.num_frames(); ++f)
    for (size_t i = 0; i < rig.points.size(); ++i)
      for (int c = 0; c < 3; ++c) out(f, 3 * static_cast<Eigen::Index>(i) + c) = c < k.dims() ? k.point(f, rig.points[i].joint)[c] : 0.0;
  return out;
}

Eigen::MatrixXd foot_point_positions_mm(const Motion& m, const FootRig& rig) {
  const Skeleton& s = m.skeleton();
  const double unit = s.unit_mm() > 0 ? s.unit_mm() : 1.0;
  Eigen::MatrixXd out(m.num_frames(), 3 * static_cast<Eigen::Index>(rig.points.size()));
  std::vector<Vec3> joints(s.num_joints()), sites(s.end_sites().size());
  for (int f = 0; f < m.num_frames(); ++f) {
    forward_kinematics(s, m.rotations_of(f), m.translations_of(f), joints.data(), sites.data());
    for (size_t k = 0; k < rig.points.size(); ++k) {
      const FootPoint& pt = rig.points[k];
      const Vec3 v = pt.joint >= 0 ? joints[pt.joint] : sites[pt.end_site];
      out.block<1, 3>(f, 3 * static_cast<Eigen::Index>(k)) = v.transpose() * unit;
    }
  }
  return out;
}

}  // namespace mdn
