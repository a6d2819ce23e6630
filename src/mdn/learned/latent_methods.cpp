#include "mdn/learned/latent_methods.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mdn/denoise/registry.hpp"
#include "mdn/denoise/windowing.hpp"
#include "mdn/filters/keyframe_interpolation.hpp"
#include "mdn/learned/prior_cache.hpp"

namespace mdn {

namespace {

torch::Tensor laplacian(const torch::Tensor& x) {  // [T, C] -> [T-2, C]
  const int64_t T = x.size(0);
  return x.narrow(0, 2, T - 2) - 2 * x.narrow(0, 1, T - 2) + x.narrow(0, 0, T - 2);
}

// Rotations of the prior's body joints at the prior's rate, as windows of `window` frames.
class LatentMethod : public Method {
 public:
  LatentMethod(std::shared_ptr<const Prior> prior, std::string name, int window)
      : prior_(std::move(prior)), vae_(prior_->vae), name_(std::move(name)) {
    req_.kinds = {ClipKind::Rotations};
    req_.any_channels = false;
    req_.joints = joint_names(prior_->skeleton, prior_->body_joints);
    req_.fps = prior_->fps;
    req_.window = window;
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  void run(const TrackView& noisy, TrackSpan out, const TrackInfo& info) const override { out = run_track(Track(noisy), info); }
  Track run_track(const Track& noisy, const TrackInfo&) const override {
    int index = 0;
    return denoise_windowed(noisy, req_.window, req_.window / 3, WindowFunction([&](const Track& w) { return window(w, index++); }));
  }
  /// One window; `index` counts the windows of this run from 0.
  virtual PoseMatrix window(const PoseMatrix& y, int index) const = 0;
  std::shared_ptr<const Prior> prior_;
  Vae vae_;
  std::string name_;
  MethodRequirements req_;
};

class LatentInterpolation : public LatentMethod {
 public:
  LatentInterpolation(std::shared_ptr<const Prior> p, std::string name, InterpolationKind kind, int step)
      : LatentMethod(std::move(p), std::move(name), 60), kind_(kind), step_(step) {}

 protected:
  PoseMatrix window(const PoseMatrix& y, int) const override {
    const Eigen::MatrixXd z = prior_->encode_mean(y);
    return prior_->decode(keyframe_interpolate(z, step_, kind_));
  }

 private:
  InterpolationKind kind_;
  int step_;
};

class LatentDescent : public LatentMethod {
 public:
  LatentDescent(std::shared_ptr<const Prior> p, std::string name, double lambda, int iterations, double lr, bool pose_penalty)
      : LatentMethod(std::move(p), std::move(name), 60), lambda_(lambda), iterations_(iterations), lr_(lr), pose_penalty_(pose_penalty) {}

 protected:
  PoseMatrix window(const PoseMatrix& yin, int) const override {
    Vae vae = vae_;
    const auto y = to_tensor(yin);
    torch::Tensor z;
    {
      torch::NoGradGuard ng;
      z = vae->encode(y).first.clone();
    }
    z.set_requires_grad(true);
    torch::optim::Adam opt({z}, torch::optim::AdamOptions(lr_));
    for (int it = 0; it < iterations_; ++it) {
      const auto x = vae->decode(z);
      auto loss = (x - y).pow(2).sum();
      if (y.size(0) >= 3) loss = loss + lambda_ * laplacian(pose_penalty_ ? x : z).abs().sum();
      // The gradient of z alone: the shared prior's parameters collect nothing, so that one
      // configured method can serve several threads.
      z.mutable_grad() = torch::autograd::grad({loss}, {z})[0];
      opt.step();
    }
    torch::NoGradGuard ng;
    return to_matrix(vae->decode(z));
  }

 private:
  double lambda_;
  int iterations_;
  double lr_;
  bool pose_penalty_;
};

class SinusoidDictionary : public LatentMethod {
 public:
  SinusoidDictionary(std::shared_ptr<const Prior> p, std::string name, SinusoidSpec spec, double beta, int iterations, double lr, bool paper)
      : LatentMethod(std::move(p), std::move(name), 60), spec_(spec), beta_(beta), iterations_(iterations), lr_(lr), paper_(paper) {}

 protected:
  PoseMatrix window(const PoseMatrix& y, int index) const override {
    SinusoidSpec s = spec_;
    s.fs = prior_->fps;
    return paper_ ? dictionary_paper(*prior_, y, s, beta_, iterations_, lr_, index).pose : dictionary_fast(*prior_, y, s, beta_, iterations_).pose;
  }

 private:
  SinusoidSpec spec_;
  double beta_;
  int iterations_;
  double lr_;
  bool paper_;
};

std::shared_ptr<const Prior> prior_of(const MethodContext& c, const ModelStore& store) { return shared_prior(c.prior, store); }

std::string param_text(const MethodSpec& s, const std::vector<std::pair<std::string, std::string>>& defaults) {
  std::string t;
  for (const auto& [k, d] : defaults) t += ":" + k + "=" + s.string(k, d);
  return t;
}

}  // namespace

double dictionary_objective(const Prior& prior, const torch::Tensor& a, const torch::Tensor& phi, const torch::Tensor& b,
                            const torch::Tensor& basis, const torch::Tensor& y, double beta) {
  torch::NoGradGuard ng;
  Vae vae = prior.vae;
  const auto x = vae->decode(sinusoid_trajectory(a, phi, b, basis));
  return (x - y).pow(2).sum().item<double>() + beta * a.abs().sum().item<double>();
}

DictionaryResult dictionary_paper(const Prior& prior, const PoseMatrix& yin, const SinusoidSpec& spec, double beta, int iterations,
                                  double lr, unsigned long long seed) {
  check_band(spec);
  auto gen = at::detail::createCPUGenerator(seed);  // this call's own generator: no global torch state
  Vae vae = prior.vae;
  const int L = vae->config().latent, H = spec.harmonics;
  const auto y = to_tensor(yin);
  const auto basis = sinusoid_basis(static_cast<int>(yin.rows()), spec);
  auto a = (0.03 * torch::randn({L, H}, gen)).set_requires_grad(true);
  auto phi = (2 * M_PI * torch::rand({L, H}, gen)).set_requires_grad(true);
  auto b = (0.03 * torch::randn({L}, gen)).set_requires_grad(true);
  torch::optim::Adam opt({a, phi, b}, torch::optim::AdamOptions(lr));
  for (int it = 0; it < iterations; ++it) {
    const auto x = vae->decode(sinusoid_trajectory(a, phi, b, basis));
    const auto loss = (x - y).pow(2).sum() + beta * a.abs().sum();
    const auto g = torch::autograd::grad({loss}, {a, phi, b});  // the shared prior's parameters collect nothing
    a.mutable_grad() = g[0];
    phi.mutable_grad() = g[1];
    b.mutable_grad() = g[2];
    opt.step();
  }
  DictionaryResult r;
  r.objective = dictionary_objective(prior, a.detach(), phi.detach(), b.detach(), basis, y, beta);
  torch::NoGradGuard ng;
  r.pose = to_matrix(vae->decode(sinusoid_trajectory(a, phi, b, basis)));
  r.decoder_passes = iterations;
  return r;
}

DictionaryResult dictionary_fast(const Prior& prior, const PoseMatrix& yin, const SinusoidSpec& spec, double beta, int iterations) {
  check_band(spec);
  Vae vae = prior.vae;
  const int T = static_cast<int>(yin.rows()), H = spec.harmonics;
  const auto y = to_tensor(yin);
  // B = [sin | cos | 1]: z = B W, W [2H + 1, L]; the last row is the bias.
  const auto B = torch::cat({sinusoid_basis(T, spec), torch::ones({T, 1})}, 1);
  DictionaryResult r;
  // Group soft-threshold of the (c_i, s_i) pairs of every latent dimension.
  auto prox = [&](const torch::Tensor& W, double t) {
    const auto c = W.narrow(0, 0, H), s = W.narrow(0, H, H);
    const auto norm = torch::sqrt(c * c + s * s + 1e-20);
    const auto k = torch::clamp_min(1 - t * beta / norm, 0.0);
    return torch::cat({c * k, s * k, W.narrow(0, 2 * H, 1)}, 0);
  };
  auto penalty = [&](const torch::Tensor& W) {
    const auto c = W.narrow(0, 0, H), s = W.narrow(0, H, H);
    return beta * torch::sqrt(c * c + s * s).sum().item<double>();
  };
  auto smooth = [&](const torch::Tensor& W) {
    ++r.decoder_passes;
    return (vae->decode(torch::matmul(B, W)) - y).pow(2).sum();
  };
  torch::Tensor W;
  {
    torch::NoGradGuard ng;
    const auto z0 = vae->encode(y).first;  // [T, L]
    const auto BtB = torch::matmul(B.t(), B) + 1e-3 * torch::eye(2 * H + 1);
    W = prox(torch::linalg::solve(BtB, torch::matmul(B.t(), z0), true), 0.0);
  }
  auto objective = [&](const torch::Tensor& Wx) {
    torch::NoGradGuard ng;
    return smooth(Wx).item<double>() + penalty(Wx);
  };
  // Stage 1: Levenberg-Marquardt. The residual is decode(B W) - y with z_t = B_t W, so the
  // Jacobian in W is the decoder's Jacobian J_t (forward mode, one call) times the basis row,
  // and the Gauss-Newton matrix is sum_t (B_t B_t^T) (x) (J_t^T J_t), [K L, K L]. The group norms
  // of the amplitude pairs enter by iteratively reweighted least squares (weight beta / |(c, s)|).
  // Stage 2: monotone FISTA on the exact objective from there (its prox makes small groups zero).
  {
    const int K = 2 * H + 1, L = vae->config().latent;
    double F = objective(W), mu = 1e-3;
    for (int it = 0; it < std::max(1, iterations); ++it) {
      torch::NoGradGuard ng;
      const auto [x, J] = vae->decode_with_jacobian(torch::matmul(B, W));
      r.decoder_passes += L + 1;
      const auto res = x - y;                                                  // [T, D]
      const auto gz = torch::matmul(J.transpose(1, 2), res.unsqueeze(-1)).squeeze(-1);  // [T, L]
      const auto G = torch::matmul(J.transpose(1, 2), J);                     // [T, L, L]
      auto Hm = torch::einsum("tk,tm,tab->kamb", {B, B, G}).reshape({K * L, K * L}) * 2;
      auto g = (torch::matmul(B.t(), gz) * 2).reshape({K * L});
      // IRLS of the penalty on rows 0..2H-1 (bias row K-1 has none).
      const auto c = W.narrow(0, 0, H), s = W.narrow(0, H, H);
      const auto w = beta / torch::sqrt(c * c + s * s + 1e-12);                // [H, L]
      const auto wfull = torch::cat({w, w, torch::zeros({1, L})}, 0).reshape({K * L});
      g = g + wfull * W.reshape({K * L});
      Hm = Hm + torch::diag(wfull);
      const auto dH = torch::diag(Hm).clamp_min(1e-9);
      bool accepted = false;
      for (int tries = 0; tries < 8 && !accepted; ++tries) {
        const auto A = Hm + torch::diag(mu * dH);
        const auto step = torch::linalg::solve(A, -g.unsqueeze(1), true).reshape({K, L});
        const auto Wn = W + step;
        const double Fn = objective(Wn);
        if (std::isfinite(Fn) && Fn < F) {
          const double rel = (F - Fn) / std::max(1e-12, F);
          W = Wn;
          F = Fn;
          mu = std::max(1e-7, mu / 3);
          accepted = true;
          if (rel < 1e-7) it = iterations;  // converged
        } else {
          mu *= 4;
        }
      }
      if (!accepted) break;
    }
  }
  double Fx = objective(W);
  torch::Tensor X = W, Yk = W;
  double t = 1.0, step = 1e-2;
  for (int it = 0; it < 5; ++it) {
    auto Yv = Yk.detach().clone().set_requires_grad(true);
    const auto gy = smooth(Yv);
    const auto grad = torch::autograd::grad({gy}, {Yv})[0];
    const double gyv = gy.item<double>();
    torch::Tensor Z;
    double gz = 0;
    for (int ls = 0; ls < 30; ++ls) {
      torch::NoGradGuard ng;
      Z = prox(Yk - step * grad, step);
      gz = smooth(Z).item<double>();
      const auto d = Z - Yk;
      if (gz <= gyv + (grad * d).sum().item<double>() + (d * d).sum().item<double>() / (2 * step) + 1e-12) break;
      step *= 0.5;
    }
    const double Fz = gz + penalty(Z);
    torch::Tensor Xnext = Fz <= Fx ? Z : X;
    const double Fnext = std::min(Fz, Fx);
    const double tn = 0.5 * (1 + std::sqrt(1 + 4 * t * t));
    Yk = Xnext + (t / tn) * (Z - Xnext) + ((t - 1) / tn) * (Xnext - X);
    X = Xnext;
    Fx = Fnext;
    t = tn;
    step *= 1.5;  // let the step grow back after a conservative backtrack
  }
  r.objective = Fx;
  torch::NoGradGuard ng;
  r.pose = to_matrix(vae->decode(torch::matmul(B, X)));
  return r;
}

void register_latent_methods(MethodRegistry& reg) {
  auto add = [&](MethodInfo info) {
    info.shipped_model = "cmu_prior.pt";  // the prior used when no --prior is given
    reg.add(std::move(info));
  };
  for (const std::string kind : {"nearest", "linear", "quadratic", "cubic"}) {
    const std::vector<std::pair<std::string, std::string>> p = {{"step", "10"}};
    add({"latent-interp-" + kind, "latent", "Encode, keep 1 latent code in `step`, " + kind + " interpolation, decode (paper 4.1; step=10 is the paper's)", p,
             {"step=1", "step=2", "step=3", "step=5", "step=10"},
             [kind, p](const MethodSpec& s, const MethodContext& c, const ModelStore& store) {
               const int step = s.integer("step", 10);
               if (step < 1) throw std::invalid_argument("method '" + s.name + "': step must be at least 1");
               return std::make_unique<LatentInterpolation>(prior_of(c, store), s.name + param_text(s, p), parse_interpolation_kind(kind), step);
             }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"lambda", "0.1"}, {"iterations", "200"}, {"lr", "0.01"}, {"penalty", "pose"}};
    add({"latent-descent", "latent", "Optimise the latent trajectory: ||f(z)-y||^2 + lambda ||Lap||_1 on the decoded pose or on z (4.2)", p,
             {"lambda=0.1:penalty=pose", "lambda=1:penalty=pose", "lambda=3:penalty=pose", "lambda=1:penalty=latent", "lambda=10:penalty=latent"},
             [p](const MethodSpec& s, const MethodContext& c, const ModelStore& store) {
               const double l = s.number("lambda", 0.1), lr = s.number("lr", 0.01);
               const int it = s.integer("iterations", 200);
               const std::string pen = s.string("penalty", "pose");
               if (pen != "pose" && pen != "latent") throw std::invalid_argument("method 'latent-descent': penalty is pose or latent");
               if (l < 0 || it < 0 || !(lr > 0)) throw std::invalid_argument("method 'latent-descent': lambda >= 0, iterations >= 0, lr > 0");
               return std::make_unique<LatentDescent>(prior_of(c, store), "latent-descent" + param_text(s, p), l, it, lr, pen == "pose");
             }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"mode", "fast"}, {"harmonics", "16"}, {"f0", "0.25"}, {"beta", "0.02"},
                                                                 {"iterations", "0"}, {"lr", "0.001"}};
    add({"sinusoid-dict", "latent",
             "Sparse sinusoidal dictionary over the latent trajectory (4.3); mode paper (Adam, 2000 it., random start seeded by the window's index in the clip) or fast (warm start, Levenberg-Marquardt, FISTA; iterations 0 = 3 LM steps)", p,
             {"harmonics=8:beta=0.02", "harmonics=12:beta=0.02", "harmonics=16:beta=0.02", "harmonics=12:beta=1", "harmonics=16:beta=1"},
             [p](const MethodSpec& s, const MethodContext& c, const ModelStore& store) {
               const std::string mode = s.string("mode", "fast");
               if (mode != "fast" && mode != "paper") throw std::invalid_argument("method 'sinusoid-dict': mode is fast or paper");
               SinusoidSpec spec;
               spec.harmonics = s.integer("harmonics", 16);
               spec.f0 = s.number("f0", 0.25);
               check_band(spec);
               const double beta = s.number("beta", 0.02), lr = s.number("lr", 0.001);
               int it = s.integer("iterations", 0);
               if (it <= 0) it = mode == "paper" ? 2000 : 3;
               if (beta < 0 || !(lr > 0)) throw std::invalid_argument("method 'sinusoid-dict': beta >= 0 and lr > 0");
               MethodSpec named = s;  // the name states the iterations actually run
               named.params.erase(std::remove_if(named.params.begin(), named.params.end(), [](const auto& kv) { return kv.first == "iterations"; }),
                                  named.params.end());
               named.params.emplace_back("iterations", std::to_string(it));
               return std::make_unique<SinusoidDictionary>(prior_of(c, store), "sinusoid-dict" + param_text(named, p), spec, beta, it, lr, mode == "paper");
             }});
  }
}

}  // namespace mdn
