#include "mdn/nn/sinusoid_basis.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mdn {

void check_band(const SinusoidSpec& s) {
  if (s.harmonics < 1 || !(s.f0 > 0) || !(s.fs > 0)) throw std::invalid_argument("sinusoid basis: harmonics, f0 and fs must be positive");
  if (!(s.f0 < s.fs / (2.0 * s.harmonics)))
    throw std::invalid_argument("sinusoid basis: f0 = " + std::to_string(s.f0) + " Hz must be below Fs / (2 Nh) = " +
                                std::to_string(s.fs / (2.0 * s.harmonics)) + " Hz");
}

torch::Tensor sinusoid_basis(int frames, const SinusoidSpec& s, torch::Dtype dtype) {
  auto n = torch::arange(frames, torch::kFloat64).unsqueeze(1);
  auto i = torch::arange(1, s.harmonics + 1, torch::kFloat64).unsqueeze(0);
  auto w = 2 * M_PI * i * s.f0 / s.fs * n;  // [T, Nh]
  return torch::cat({torch::sin(w), torch::cos(w)}, 1).to(dtype);
}

torch::Tensor sinusoid_trajectory(const torch::Tensor& a, const torch::Tensor& phi, const torch::Tensor& b, const torch::Tensor& basis) {
  const auto c = a * torch::cos(phi), s = a * torch::sin(phi);  // [..., D, Nh]
  const auto w = torch::cat({c, s}, -1);                          // [..., D, 2Nh]
  return torch::matmul(basis, w.transpose(-1, -2)) + b.unsqueeze(-2);  // [..., T, D]
}

}  // namespace mdn
