#include "mdn/data/mirror.hpp"

#include <cctype>

namespace mdn {

std::string mirrored_name(const std::string& n) {
  auto swap_word = [](const std::string& s, const std::string& a, const std::string& b) -> std::string {
    auto p = s.find(a);
    if (p == std::string::npos) return "";
    return s.substr(0, p) + b + s.substr(p + a.size());
  };
  for (auto [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"left", "right"}, {"right", "left"}, {"Left", "Right"}, {"Right", "Left"}, {"LEFT", "RIGHT"}, {"RIGHT", "LEFT"}}) {
    std::string r = swap_word(n, a, b);
    if (!r.empty()) return r;
  }
  const size_t L = n.size();
  if (L >= 2 && (n[0] == 'l' || n[0] == 'r' || n[0] == 'L' || n[0] == 'R') && std::isupper(static_cast<unsigned char>(n[1])))
    return std::string(1, n[0] == 'l' ? 'r' : n[0] == 'r' ? 'l' : n[0] == 'L' ? 'R' : 'L') + n.substr(1);
  if (L >= 2 && (n[0] == 'L' || n[0] == 'R') && (n[1] == '_' || n[1] == '.'))
    return std::string(1, n[0] == 'L' ? 'R' : 'L') + n.substr(1);
  if (L >= 2 && (n[L - 1] == 'L' || n[L - 1] == 'R' || n[L - 1] == 'l' || n[L - 1] == 'r') && (n[L - 2] == '_' || n[L - 2] == '.')) {
    const char c = n[L - 1];
    return n.substr(0, L - 1) + (c == 'L' ? 'R' : c == 'R' ? 'L' : c == 'l' ? 'r' : 'l');
  }
  return "";
}

Mirror find_mirror(const Skeleton& s, const std::vector<int>& body) {
  Mirror m;
  const int K = static_cast<int>(body.size());
  m.partner.resize(K);
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < K; ++k) {
    m.partner[k] = k;
    const std::string other = mirrored_name(s.joint(body[k]).name);
    if (other.empty()) continue;
    for (int q = 0; q < K; ++q)
      if (s.joint(body[q]).name == other) {
        m.partner[k] = q;
        if (k < q) pairs.push_back({body[k], body[q]});
      }
  }
  if (pairs.empty()) {
    m.reason = "no left/right joint pairs found by name";
    return m;
  }
  double best = 1e300;
  for (int axis = 0; axis < 3; ++axis) {
    double err = 0, scale = 0;
    for (auto [a, b] : pairs) {
      const Vec3 &oa = s.joint(a).offset, &ob = s.joint(b).offset;
      for (int i = 0; i < 3; ++i) err += i == axis ? std::abs(oa[i] + ob[i]) : std::abs(oa[i] - ob[i]);
      scale += oa.norm() + ob.norm();
    }
    const double rel = err / std::max(1e-12, scale);
    if (rel < best) {
      best = rel;
      m.axis = axis;
    }
  }
  m.valid = best < 0.1;
  if (!m.valid) m.reason = "left/right offsets are not mirror images";
  return m;
}

PoseMatrix mirror_pose(const PoseMatrix& pose, const Mirror& m) {
  PoseMatrix out(pose.rows(), pose.cols());
  const int K = static_cast<int>(m.partner.size());
  for (int k = 0; k < K; ++k) {
    const int q = m.partner[k];
    for (int i = 0; i < 3; ++i) {
      // -M v: the component along the mirror axis keeps its sign, the other two flip.
      const double sign = i == m.axis ? 1.0 : -1.0;
      out.col(3 * q + i) = sign * pose.col(3 * k + i);
    }
  }
  return out;
}

}  // namespace mdn
