#include "mdn/noise/keypoint_noise.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "mdn/filters/gaussian_filter.hpp"

namespace mdn {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The side-free name of a point and its side (+1 left, -1 right, 0 none): "left_knee", "LKnee",
// "l_knee", "knee_l", "lThigh".
std::pair<std::string, int> side_of(const std::string& name) {
  const std::string s = lower(name);
  for (const auto& [prefix, side] : std::vector<std::pair<std::string, int>>{{"left_", 1}, {"right_", -1}, {"left", 1}, {"right", -1}, {"l_", 1}, {"r_", -1}})
    if (s.rfind(prefix, 0) == 0) return {s.substr(prefix.size()), side};
  for (const auto& [suffix, side] : std::vector<std::pair<std::string, int>>{{"_left", 1}, {"_right", -1}, {"_l", 1}, {"_r", -1}})
    if (s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0) return {s.substr(0, s.size() - suffix.size()), side};
  if (name.size() > 1 && (name[0] == 'L' || name[0] == 'R') && std::isupper(static_cast<unsigned char>(name[1])))
    return {lower(name.substr(1)), name[0] == 'L' ? 1 : -1};
  return {s, 0};
}

bool limb_word(const std::string& base, bool arms) {
  static const char* const arm[] = {"shoulder", "elbow", "wrist", "hand", "pinky", "index", "thumb", "collar"};
  static const char* const leg[] = {"hip", "knee", "ankle", "foot", "toe", "heel"};
  for (const char* w : arms ? std::vector<const char*>(std::begin(arm), std::end(arm)) : std::vector<const char*>(std::begin(leg), std::end(leg)))
    if (base.find(w) != std::string::npos) return true;
  return false;
}

}  // namespace

KeypointNoiseSpec keypoint_noise_preset(const std::string& name) {
  KeypointNoiseSpec s;
  if (name == "gaussian") return s;
  if (name == "estimator") {
    s.sigma = 10;
    s.drift_sigma = 20;
    s.outlier_probability = 0.005;
    s.swap_probability = 0.005;
    s.missing_probability = 0.01;
    return s;
  }
  throw std::invalid_argument("expected gaussian or estimator for keypoints, found '" + name + "'");
}

KeypointNoiseSpec scaled_keypoint_noise(KeypointNoiseSpec s, double sigma_scale, double rate_scale) {
  s.sigma *= sigma_scale;
  s.drift_sigma *= sigma_scale;
  s.outlier_probability *= rate_scale;
  s.swap_probability *= rate_scale;
  s.missing_probability *= rate_scale;
  return s;
}

std::string describe(const KeypointNoiseSpec& s) {
  return fmt::format("keypoint noise: jitter {:g}, drift {:g} over {:g} s, outliers {:g} x {:g}, swaps {:g} (up to {} frames), missing {:g} (up to {} frames)",
                     s.sigma, s.drift_sigma, s.drift_time, s.outlier_probability, s.outlier_magnitude, s.swap_probability, s.swap_max_frames,
                     s.missing_probability, s.missing_max_frames);
}

std::vector<std::pair<int, int>> limb_pairs(const KeypointLayout& layout, bool arms) {
  std::vector<std::pair<int, int>> pairs;
  const auto& names = layout.point_names();
  for (size_t a = 0; a < names.size(); ++a) {
    const auto [base, side] = side_of(names[a]);
    if (side != 1 || !limb_word(base, arms)) continue;
    for (size_t b = 0; b < names.size(); ++b) {
      const auto [base_b, side_b] = side_of(names[b]);
      if (side_b == -1 && base_b == base) pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
  }
  return pairs;
}

Keypoints noisy_keypoints(const Keypoints& clean, const KeypointNoiseSpec& s, double unit, unsigned long long seed, std::vector<std::uint8_t>* affected) {
  Keypoints out = clean;
  const int T = clean.num_frames(), P = clean.num_points(), D = clean.dims();
  if (affected) affected->assign(static_cast<size_t>(T) * P, 0);
  if (T == 0) return out;
  const double scale = 1.0 / (unit > 0 ? unit : 1.0);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> uniform(0, 1);
  Eigen::MatrixXd noise(T, P * D);
  for (int f = 0; f < T; ++f)
    for (int c = 0; c < P * D; ++c) noise(f, c) = s.sigma * normal(rng);
  if (s.drift_sigma > 0) {
    Eigen::MatrixXd white(T, P * D);
    for (int f = 0; f < T; ++f)
      for (int c = 0; c < P * D; ++c) white(f, c) = normal(rng);
    const double sigma_frames = s.drift_time * clean.fps();
    Eigen::MatrixXd drift = gaussian_filter(white, sigma_frames);
    // A Gaussian of sigma frames leaves white noise with std 1 / sqrt(2 sqrt(pi) sigma).
    noise += drift * (s.drift_sigma * std::sqrt(2 * std::sqrt(M_PI) * std::max(sigma_frames, 1e-9)));
  }
  for (int f = 0; f < T; ++f)
    for (int k = 0; k < P; ++k)
      if (uniform(rng) < s.outlier_probability) {
        Eigen::VectorXd dir(D);
        for (int c = 0; c < D; ++c) dir[c] = normal(rng);
        dir *= s.outlier_magnitude / std::max(dir.norm(), 1e-12);
        for (int c = 0; c < D; ++c) noise(f, k * D + c) += dir[c];
      }
  for (int f = 0; f < T; ++f)
    for (int k = 0; k < P; ++k) {
      if (clean.missing(f, k)) continue;
      for (int c = 0; c < D; ++c) out.point(f, k)[c] += scale * noise(f, k * D + c);
    }
  // Swaps of one limb's left and right points, on the noisy positions.
  const std::vector<std::pair<int, int>> limbs[2] = {limb_pairs(clean.layout(), true), limb_pairs(clean.layout(), false)};
  std::uniform_int_distribution<int> run(1, std::max(1, s.swap_max_frames)), hole(1, std::max(1, s.missing_max_frames));
  for (int f = 0; f < T; ++f) {
    if (!(uniform(rng) < s.swap_probability)) continue;
    const auto& pairs = limbs[uniform(rng) < 0.5 ? 0 : 1];
    const int n = run(rng);
    for (int g = f; g < std::min(T, f + n); ++g)
      for (const auto& [a, b] : pairs) {
        std::swap_ranges(out.point(g, a), out.point(g, a) + D, out.point(g, b));
        if (affected) (*affected)[static_cast<size_t>(g) * P + a] = (*affected)[static_cast<size_t>(g) * P + b] = 1;
      }
  }
  for (int k = 0; k < P; ++k)
    for (int f = 0; f < T; ++f) {
      if (!(uniform(rng) < s.missing_probability)) continue;
      const int n = hole(rng);
      for (int g = f; g < std::min(T, f + n); ++g) {
        std::fill(out.point(g, k), out.point(g, k) + D, std::numeric_limits<double>::quiet_NaN());
        if (affected) (*affected)[static_cast<size_t>(g) * P + k] = 1;
        if (out.has_confidence()) out.set_confidence(g, k, 0.0);
      }
    }
  return out;
}

}  // namespace mdn
