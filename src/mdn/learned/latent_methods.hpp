// The latent-space denoisers of the paper's section 4, over a VAE prior.
//
// Contract. Each works on windows of the prior's body pose at the prior's frame rate:
//  - latent interpolation (4.1): posterior means of the noisy frames, 1 code in `step` kept,
//    rebuilt by nearest/linear/quadratic/cubic interpolation (filters/keyframe_interpolation),
//    decoded;
//  - latent descent (4.2 over the latent): z minimises ||f(z) - y||^2 + lambda ||Lap f(z)||_1
//    (penalty "pose") or ||f(z) - y||^2 + lambda ||Lap z||_1 (penalty "latent"), from z = the
//    posterior means, by Adam;
//  - sinusoid dictionary (4.3, equations 5 and 6): every latent dimension is a sum of Nh
//    harmonics plus a bias; the objective is ||f(z) - y||^2 + beta sum |a_i| (squared error
//    summed over frames and components). Mode "paper": the paper's procedure (amplitudes and
//    biases from N(0, 0.03), phases uniform, Adam at 1e-3 for 2000 iterations), the random start
//    of a clip's window k drawn from a generator of its own seeded with k. Mode "fast":
//    the trajectory is linear in (a cos phi, a sin phi) = W, so start from the least-squares fit
//    of the posterior means, run `iterations` (default 3) Levenberg-Marquardt steps on W through the
//    decoder's forward-mode Jacobian (the amplitude norms by reweighted least squares), then 5
//    monotone FISTA steps on the exact objective (the prox of the amplitude penalty, a group
//    soft-threshold, makes small harmonics exactly zero).
// Whole clips go through windows of `window` frames with cross-faded overlaps.
#pragma once

#include <memory>

#include "mdn/denoise/method.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/nn/prior.hpp"
#include "mdn/nn/sinusoid_basis.hpp"

namespace mdn {

struct DictionaryResult {
  PoseMatrix pose;
  double objective = 0;
  int decoder_passes = 0;
};

/// The dictionary objective of a pose track y under amplitude/phase/bias parameters [D, Nh], [D].
double dictionary_objective(const Prior& prior, const torch::Tensor& amplitude, const torch::Tensor& phase, const torch::Tensor& bias,
                            const torch::Tensor& basis, const torch::Tensor& y, double beta);

DictionaryResult dictionary_paper(const Prior& prior, const PoseMatrix& y, const SinusoidSpec& spec, double beta, int iterations,
                                  double lr, unsigned long long seed);
DictionaryResult dictionary_fast(const Prior& prior, const PoseMatrix& y, const SinusoidSpec& spec, double beta, int iterations);

}  // namespace mdn
