#include "mdn/feet/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mdn/core/missing_points.hpp"
#include "mdn/feet/contact_features.hpp"
#include "mdn/filters/gaussian_filter.hpp"
#include "mdn/util/runs.hpp"


namespace mdn {

bool FootContacts::any(int f) const {
  for (const auto& p : on)
    if (p[f]) return true;
  return false;
}

namespace {

// Velocities (mm/s) by central differences over `span` frames each side, one-sided at the ends.
Eigen::MatrixXd velocities(const Eigen::MatrixXd& x, double fps, Eigen::Index span = 1) {
  const Eigen::Index T = x.rows();
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(T, x.cols());
  for (Eigen::Index f = 0; f < T; ++f) {
    const Eigen::Index a = std::max<Eigen::Index>(0, f - span), b = std::min<Eigen::Index>(T - 1, f + span);
    if (b > a) v.row(f) = (x.row(b) - x.row(a)) * fps / static_cast<double>(b - a);
  }
  return v;
}

// Whether point k is low (`height` above its floor) and slow (velocity rows of v) on frame f.
bool still(const Eigen::MatrixXd& v, int k, int f, double height, const ContactOptions& o) {
  return height < o.height_mm && v.block<1, 3>(f, 3 * k).norm() < o.speed_mm_s;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

// The lowest speed some point keeps on a tenth of the frames, by differences over a fifteenth of a
// second (so that a clean clip's white noise reads the same at any rate).
double stillest_speed_mm_s(const Eigen::MatrixXd& x, double fps) {
  const Eigen::MatrixXd v = velocities(x, fps, std::max<Eigen::Index>(1, std::lround(fps / 30)));
  double lowest = 0;
  for (Eigen::Index k = 0; k < x.cols() / 3; ++k) {
    std::vector<double> speed(x.rows());
    for (Eigen::Index f = 0; f < x.rows(); ++f) speed[f] = v.block<1, 3>(f, 3 * k).norm();
    const double q = quantile(speed, 0.1);
    lowest = k == 0 ? q : std::min(lowest, q);
  }
  return lowest;
}

// Positions resampled linearly from `fps` to `to_fps` (the same matrix when the rates agree).
Eigen::MatrixXd resampled(const Eigen::MatrixXd& x, double fps, double to_fps) {
  if (std::abs(fps - to_fps) < 1e-9 || x.rows() < 2) return x;
  const Eigen::Index T = x.rows(), n = std::max<Eigen::Index>(2, std::lround(static_cast<double>(T - 1) * to_fps / fps) + 1);
  Eigen::MatrixXd y(n, x.cols());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double at = std::min(static_cast<double>(T - 1), static_cast<double>(i) * fps / to_fps);
    const Eigen::Index a = std::min<Eigen::Index>(T - 2, static_cast<Eigen::Index>(at));
    const double w = at - static_cast<double>(a);
    y.row(i) = (1 - w) * x.row(a) + w * x.row(a + 1);
  }
  return y;
}

// The learned detector's contacts of every point, read back at the clip's own frames.
std::vector<std::vector<std::uint8_t>> learned_contacts(const ContactNet& net, const Eigen::MatrixXd& positions, double fps, UpAxis up,
                                                        const std::vector<int>& point_leg, int min_run) {
  const Eigen::MatrixXd x = resampled(positions, fps, net.fps);
  const auto features = contact_features(x, point_leg, up);
  const Eigen::Index T = positions.rows(), n = x.rows();
  std::vector<std::vector<std::uint8_t>> on(features.size(), std::vector<std::uint8_t>(T, 0));
  for (size_t k = 0; k < features.size(); ++k) {
    const Eigen::VectorXf z = net.logits(features[k]);
    for (Eigen::Index f = 0; f < T; ++f) on[k][f] = z(std::min<Eigen::Index>(n - 1, std::lround(static_cast<double>(f) * net.fps / fps))) > net.threshold;
    drop_short_runs(on[k], min_run);
  }
  return on;
}

}  // namespace

int min_run_frames(const ContactOptions& o, double fps) { return std::max(1, static_cast<int>(o.min_run_s * fps + 0.5)); }

FootContacts detect_contacts(const Eigen::MatrixXd& positions, double fps, UpAxis up, const ContactOptions& o, const std::vector<int>& point_leg) {
  if (positions.cols() % 3) throw std::invalid_argument("detect_contacts: positions must have 3 columns per point");
  FootContacts c;
  c.up = up;
  c.frames = static_cast<int>(positions.rows());
  const int P = static_cast<int>(positions.cols() / 3), T = c.frames;
  if (T == 0 || P == 0) return c;
  const bool noisy = coordinate_jitter_mm(positions) > o.noisy_jitter_mm;
  const bool learned = o.learned && static_cast<int>(point_leg.size()) == P;
  const bool drifting = learned && !noisy && stillest_speed_mm_s(positions, fps) > o.still_speed_mm_s;
  const ContactNet* net = learned && (noisy || drifting) ? (o.net ? o.net : shipped_contact_net()) : nullptr;
  const double sigma = (noisy || net ? o.smooth_s : o.clean_smooth_s) * fps;
  if (net && net->channels != kContactFeatures) throw std::invalid_argument("detect_contacts: the contact detector reads " + std::to_string(net->channels) + " channels, not " + std::to_string(kContactFeatures));
  const Eigen::MatrixXd s = sigma > 0.05 ? gaussian_filter(positions, sigma) : positions;  // the floors read it either way
  // Velocities are smoothed themselves (not differentiated after smoothing), so that the
  // reflection at a clip's ends does not stop a moving foot there. The detector needs neither.
  const Eigen::MatrixXd raw_v = net ? Eigen::MatrixXd() : velocities(positions, fps);
  const Eigen::MatrixXd sv = net ? Eigen::MatrixXd() : sigma > 0.05 ? gaussian_filter(raw_v, sigma) : raw_v;
  c.floor_mm.resize(P);
  c.on.assign(P, std::vector<std::uint8_t>(T, 0));
  for (int k = 0; k < P; ++k) {
    std::vector<double> h(T);
    for (int f = 0; f < T; ++f) h[f] = up.sign * s(f, 3 * k + up.axis);
    c.floor_mm[k] = quantile(h, o.floor_quantile);
    if (net) continue;
    for (int f = 0; f < T; ++f) c.on[k][f] = still(sv, k, f, h[f] - c.floor_mm[k], o);
    drop_short_runs(c.on[k], min_run_frames(o, fps));
    // Smoothing shrinks a run by about its width. On a clean clip each edge moves outwards, up to
    // 3 sigma, while the raw point is still and low; on a noisy one, where the raw point cannot
    // tell, by 2/3 sigma (the shrink measured on the validation splits, docs/feet.md).
    const int reach = noisy ? static_cast<int>(std::lround(2 * sigma / 3)) : static_cast<int>(std::ceil(3 * sigma));
    auto& on = c.on[k];
    auto grow = [&](int f) { return noisy || still(raw_v, k, f, up.sign * positions(f, 3 * k + up.axis) - c.floor_mm[k], o); };
    for (const auto& [a, b] : contact_runs(c, k)) {
      for (int f = a - 1; f >= std::max(0, a - reach) && !on[f] && grow(f); --f) on[f] = 1;
      for (int f = b; f < std::min(T, b + reach) && !on[f] && grow(f); ++f) on[f] = 1;
    }
  }
  if (net) c.on = learned_contacts(*net, positions, fps, up, point_leg, min_run_frames(o, fps));
  c.ground_mm = *std::min_element(c.floor_mm.begin(), c.floor_mm.end());
  return c;
}

FootContacts detect_contacts(const Motion& m, const FootRig& rig, const ContactOptions& o) {
  if (rig.empty()) {
    FootContacts c;
    c.frames = m.num_frames();
    return c;
  }
  std::vector<int> legs;
  for (const FootPoint& p : rig.points) legs.push_back(p.leg);
  return detect_contacts(foot_point_positions_mm(m, rig), m.fps(), find_up_axis(m, rig), o, legs);
}

FootContacts detect_contacts(const Keypoints& k, const FootRig& rig, double unit_mm, const ContactOptions& o) {
  if (rig.empty() || k.dims() != 3) {
    FootContacts c;
    c.frames = k.num_frames();
    return c;
  }
  std::vector<double> filled;
  fill_missing_points(k.data(), filled, k.num_frames(), k.num_points(), 3);
  Keypoints seen = k;
  std::copy(filled.begin(), filled.end(), seen.data());
  std::vector<int> legs;
  for (const FootPoint& p : rig.points) legs.push_back(p.leg);
  return detect_contacts(foot_point_positions(seen, rig) * unit_mm, k.fps(), find_up_axis(seen, rig), o, legs);
}

std::vector<std::pair<int, int>> contact_runs(const FootContacts& c, int k) { return runs_of(c.on[k]); }

ContactAgreement compare_contacts(const FootContacts& est, const FootContacts& ref) {
  if (est.points() != ref.points() || est.frames != ref.frames) throw std::invalid_argument("compare_contacts: different points or frames");
  ContactAgreement a;
  for (int k = 0; k < ref.points(); ++k)
    for (int f = 0; f < ref.frames; ++f) {
      ++a.point_frames;
      a.agree += est.on[k][f] == ref.on[k][f];
      a.ref_on += ref.on[k][f];
      a.est_on += est.on[k][f];
      a.both_on += est.on[k][f] && ref.on[k][f];
    }
  return a;
}

void ContactAgreement::add(const ContactAgreement& o) {
  point_frames += o.point_frames;
  agree += o.agree;
  ref_on += o.ref_on;
  est_on += o.est_on;
  both_on += o.both_on;
}

double contact_agreement(const FootContacts& a, const FootContacts& b) {
  if (a.points() != b.points() || a.frames != b.frames) throw std::invalid_argument("contact_agreement: different points or frames");
  long same = 0, n = 0;
  for (int k = 0; k < a.points(); ++k)
    for (int f = 0; f < a.frames; ++f) same += a.on[k][f] == b.on[k][f], ++n;
  return n ? static_cast<double>(same) / n : 1.0;
}

}  // namespace mdn
