#include "mdn/train/training_windows.hpp"

#include <algorithm>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

#include "mdn/io/input_error.hpp"

namespace mdn {

std::mt19937_64 window_rng(unsigned long long seed, int epoch, int step, int index) {
  auto mix = [](unsigned long long z) {  // splitmix64's finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  unsigned long long h = mix(seed + 0x9e3779b97f4a7c15ULL);
  for (unsigned long long v : {static_cast<unsigned long long>(epoch), static_cast<unsigned long long>(step), static_cast<unsigned long long>(index)})
    h = mix(h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)));
  return std::mt19937_64(h);
}

at::Generator torch_generator(unsigned long long seed, int epoch, int step) {
  return at::detail::createCPUGenerator(window_rng(seed, epoch, step, -2)());
}

WindowSampler::WindowSampler(const PoseCache& poses, int T, const Mirror* mirror) : poses_(poses), train_(poses.of_split(Split::Train)), T_(T), mirror_(mirror) {
  for (int c : train_) {
    const int64_t rows = poses.clips()[c].rows;
    frames_ += rows;
    if (rows > T) {
      eligible_.push_back(c);
      weights_.push_back(static_cast<double>(rows - T + 1));
      fastest_.push_back(std::min(kFastest, static_cast<double>(rows - 2) / std::max(1, T - 1)));
    }
  }
  if (eligible_.empty()) throw InputError("--data", "no training clip is longer than the window (" + std::to_string(T) + " frames)");
}

PoseMatrix WindowSampler::draw(std::mt19937_64& rng) const {
  std::discrete_distribution<int> pick(weights_.begin(), weights_.end());
  std::uniform_real_distribution<double> u(0, 1);
  const int k = pick(rng), clip = eligible_[k];
  const int64_t rows = poses_.clips()[clip].rows;
  const double speed = mirror_ ? kSlowest * std::pow(fastest_[k] / kSlowest, u(rng)) : 1.0;
  const double span = (T_ - 1) * speed;
  const double start = mirror_ ? u(rng) * (rows - 1 - span) : std::floor(u(rng) * static_cast<double>(rows - T_ + 1));
  auto at = [&](int t) { return std::min(static_cast<int64_t>(start + t * speed), rows - 2); };
  const int64_t first = std::max<int64_t>(0, at(0) - 1), last = std::min(rows - 1, at(T_ - 1) + 2);
  const PoseMatrix c = poses_.read(clip, first, last - first + 1);
  auto row = [&](int64_t i) { return c.row(std::clamp(i, first, last) - first); };
  PoseMatrix w(T_, c.cols());
  for (int t = 0; t < T_; ++t) {
    const double x = start + t * speed;
    const int64_t i = at(t);
    const double a = x - i, a2 = a * a, a3 = a2 * a;
    // Catmull-Rom through frames i - 1 .. i + 2: linear interpolation at a random fractional
    // offset takes 15-17% of real motion's acceleration away (Bandai walk and dash at speed 1,
    // numpy), this 6-8%, so the clean targets stay as sharp as the motion a user brings.
    w.row(t) = 0.5 * (2 * row(i) + (row(i + 1) - row(i - 1)) * a + (2 * row(i - 1) - 5 * row(i) + 4 * row(i + 1) - row(i + 2)) * a2 +
                      (3 * row(i) - row(i - 1) - 3 * row(i + 1) + row(i + 2)) * a3);
  }
  if (mirror_) {
    if (u(rng) < 0.5) w = w.colwise().reverse().eval();
    if (mirror_->valid && u(rng) < 0.5) w = mirror_pose(w, *mirror_);
  }
  make_axis_angle_continuous(w);
  return w;
}

std::vector<NoiseKind> mixture_kinds(const std::vector<std::string>& mixture_noises) {
  if (mixture_noises.empty()) throw InputError("--mixture-noises", "name at least one of correlated, spikes, dropout");
  std::vector<NoiseKind> kinds;
  for (const auto& k : mixture_noises) {
    NoiseKind kind = NoiseKind::Gaussian;
    try {
      kind = parse_noise_kind(k);
    } catch (const std::invalid_argument&) {
    }
    if (kind == NoiseKind::Gaussian) throw InputError("--mixture-noises", "expected correlated, spikes or dropout, found '" + k + "'");
    kinds.push_back(kind);
  }
  return kinds;
}

NoiseSpec draw_noise(const NoiseDraw& o, double sigma_hi, std::mt19937_64& rng) {
  const std::vector<NoiseKind>& others = o.others;
  std::uniform_real_distribution<double> u(0, 1);
  NoiseSpec n;
  n.space = o.space;
  n.sigma = o.sigma_draw == "log" ? o.sigma_min * std::pow(sigma_hi / o.sigma_min, u(rng)) : o.sigma_min + (sigma_hi - o.sigma_min) * u(rng);
  if (o.noise == "gaussian") return n;
  const double r = u(rng);
  const double g = o.gaussian_share, rest = (1 - g) / static_cast<double>(others.size());
  if (r < g) return n;
  n.kind = others[std::min(others.size() - 1, static_cast<size_t>((r - g) / rest))];
  if (n.kind == NoiseKind::Correlated) {
    n.correlation_time = 0.03 + 0.2 * u(rng);
  } else if (n.kind == NoiseKind::Spikes) {
    n.spike_probability = 0.005 + 0.05 * u(rng);
    n.spike_magnitude = 0.2 + 0.8 * u(rng);
  } else if (n.kind == NoiseKind::Dropout) {
    n.dropout_probability = 0.005 + 0.05 * u(rng);
    n.dropout_max_frames = 2 + static_cast<int>(13 * u(rng));
  }
  return n;
}

NoiseSpec corrupt_window(PoseMatrix& w, double fps, const NoiseDraw& o, double sigma_hi, std::mt19937_64& rng) {
  const NoiseSpec n = draw_noise(o, sigma_hi, rng);
  add_noise(w, fps, n, rng);
  if ((n.kind == NoiseKind::Spikes || n.kind == NoiseKind::Dropout) && o.mixture_jitter != "none") {
    NoiseSpec g;
    g.space = o.space;
    const double u = std::uniform_real_distribution<double>(0, 1)(rng);
    g.sigma = o.mixture_jitter == "log" ? std::min(o.sigma_min, 0.05) * std::pow(0.05 / std::min(o.sigma_min, 0.05), u) : 0.05 * u;
    add_noise(w, fps, g, rng);
  }
  return n;
}

}  // namespace mdn
