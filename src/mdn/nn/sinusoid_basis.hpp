// The sinusoidal decomposition of equation (5): x[n] = sum_{i=1..Nh} a_i sin(2 pi i f0 n / Fs + phi_i) + b.
//
// Contract. Since a sin(w n + phi) = (a cos phi) sin(w n) + (a sin phi) cos(w n), a trajectory is
// linear in the pairs (c_i, s_i) = (a_i cos phi_i, a_i sin phi_i): `basis` returns the T x (2 Nh)
// matrix [sin(w_i n) | cos(w_i n)] (columns i and Nh + i belong to harmonic i), with n = 0..T-1.
// `check_band` enforces the paper's condition f0 < Fs / (2 Nh) (every harmonic below Nyquist).
#pragma once

#include <torch/torch.h>

namespace mdn {

struct SinusoidSpec {
  int harmonics = 16;
  double f0 = 0.25;   // Hz
  double fs = 30.0;   // Hz
};

/// std::invalid_argument when f0 >= fs / (2 harmonics) or a value is not positive.
void check_band(const SinusoidSpec& s);
torch::Tensor sinusoid_basis(int frames, const SinusoidSpec& s, torch::Dtype dtype = torch::kFloat32);
/// Trajectories [..., T, D] from amplitudes and phases [..., D, Nh] and biases [..., D].
torch::Tensor sinusoid_trajectory(const torch::Tensor& amplitude, const torch::Tensor& phase, const torch::Tensor& bias,
                                  const torch::Tensor& basis);

}  // namespace mdn
