#include "mdn/nn/denoiser_nets.hpp"

#include <stdexcept>

namespace mdn {

nlohmann::json DenoiserNetConfig::to_json() const {
  nlohmann::json j = {{"arch", arch},     {"input_dim", input_dim}, {"window", window}, {"hidden", hidden},
          {"layers", layers}, {"fc", fc},               {"latent", latent},  {"base_sigma", base_sigma},
          {"gate", gate}, {"lookahead", lookahead}, {"skip", skip},
          {"sinusoid", {{"harmonics", sinusoid.harmonics}, {"f0", sinusoid.f0}, {"fs", sinusoid.fs}}}};
  if (arch == "gru-stream") j["window_head"] = true;  // the form read (the first models had none)
  return j;
}

DenoiserNetConfig DenoiserNetConfig::from_json(const nlohmann::json& j) {
  DenoiserNetConfig c;
  c.arch = j.at("arch").get<std::string>();
  c.input_dim = j.at("input_dim").get<int>();
  c.window = j.at("window").get<int>();
  c.hidden = j.at("hidden").get<int>();
  c.layers = j.at("layers").get<int>();
  c.fc = j.value("fc", 512);
  c.latent = j.value("latent", 28);
  c.base_sigma = j.value("base_sigma", 0.0);
  c.gate = j.value("gate", false);
  c.lookahead = j.value("lookahead", 0);
  c.skip = j.value("skip", false);
  if (c.arch == "gru-stream" && !j.value("window_head", false))
    throw std::invalid_argument("a gru-stream model of the first form (a GRU over stacked frames), which mdn no longer reads");
  if (j.contains("sinusoid")) {
    c.sinusoid.harmonics = j["sinusoid"].at("harmonics").get<int>();
    c.sinusoid.f0 = j["sinusoid"].at("f0").get<double>();
    c.sinusoid.fs = j["sinusoid"].at("fs").get<double>();
  }
  if (c.input_dim < 3 || c.input_dim > 3000 || c.window < 3 || c.window > 10000 || c.hidden < 1 || c.hidden > 8192 || c.layers < 1 ||
      c.layers > 16 || c.fc < 1 || c.fc > 16384 || c.latent < 1 || c.latent > 4096 ||
      c.lookahead < 0 || c.lookahead > 256)
    throw std::invalid_argument("denoiser configuration out of range");
  return c;
}

DenoiserNetImpl::DenoiserNetImpl(const DenoiserNetConfig& c, Vae source) : config_(c) {
  mean = register_buffer("mean", torch::zeros({c.input_dim}));
  std = register_buffer("std", torch::ones({c.input_dim}));
  const int D = c.input_dim, H = c.hidden;
  if (c.arch == "lstm-sinusoid") {
    check_band(c.sinusoid);
    lstm = register_module("lstm", torch::nn::LSTM(torch::nn::LSTMOptions(D, H).num_layers(c.layers).bidirectional(true).batch_first(true)));
    fc1 = register_module("fc1", torch::nn::Linear(c.window * 2 * H, c.fc));
    fc2 = register_module("fc2", torch::nn::Linear(c.fc, c.fc));
    head = register_module("head", torch::nn::Linear(c.fc, c.latent * (2 * c.sinusoid.harmonics + 1)));
    basis = register_buffer("basis", sinusoid_basis(c.window, c.sinusoid));
  } else if (c.arch == "mixer") {
    if (c.base_sigma > 0) {
      const int R = static_cast<int>(4 * c.base_sigma + 0.5);
      auto k = torch::exp(-0.5 * torch::pow(torch::arange(-R, R + 1, torch::kFloat32) / c.base_sigma, 2));
      smoothing = register_buffer("smoothing", (k / k.sum()).reshape({1, 1, -1}));
    }
    embed = register_module("embed", torch::nn::Linear(c.base_sigma > 0 ? 2 * D : D, H));
    time_mlp = register_module("time_mlp", torch::nn::ModuleList());
    channel_mlp = register_module("channel_mlp", torch::nn::ModuleList());
    norms = register_module("norms", torch::nn::ModuleList());
    for (int l = 0; l < c.layers; ++l) {
      time_mlp->push_back(torch::nn::Sequential(torch::nn::Linear(c.window, c.fc), torch::nn::GELU(), torch::nn::Linear(c.fc, c.window)));
      channel_mlp->push_back(torch::nn::Sequential(torch::nn::Linear(H, 2 * H), torch::nn::GELU(), torch::nn::Linear(2 * H, H)));
      norms->push_back(torch::nn::LayerNorm(torch::nn::LayerNormOptions({H})));
      norms->push_back(torch::nn::LayerNorm(torch::nn::LayerNormOptions({H})));
    }
    out = register_module("out", torch::nn::Linear(H, D));
    torch::NoGradGuard ng;
    out->weight.zero_();
    out->bias.zero_();
  } else if (c.arch == "gru-stream") {
    const int L = c.lookahead;
    gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(D, H).num_layers(c.layers).batch_first(true)));
    fc1 = register_module("fc1", torch::nn::Linear(H + (L + 1) * D + L, c.fc));
    out = register_module("out", torch::nn::Linear(c.fc, D));
    if (c.skip) skip = register_module("skip", torch::nn::Linear(torch::nn::LinearOptions((L + 1) * D, D).bias(false)));
    torch::NoGradGuard ng;  // starts as the identity: every frame its noisy self
    out->weight.zero_();
    out->bias.zero_();
    if (c.skip) skip->weight.zero_();
  } else if (c.arch == "bigru" || c.arch == "bigru-prior") {
    const bool base = c.arch == "bigru" && c.base_sigma > 0;
    if (base) {
      const int R = static_cast<int>(4 * c.base_sigma + 0.5);
      auto k = torch::exp(-0.5 * torch::pow(torch::arange(-R, R + 1, torch::kFloat32) / c.base_sigma, 2));
      smoothing = register_buffer("smoothing", (k / k.sum()).reshape({1, 1, -1}));
    }
    if (c.gate && !base) throw std::invalid_argument("the gate needs bigru with a base (base_sigma > 0)");
    const int in = base ? 2 * D + (c.gate ? 1 : 0) : D;
    gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(in, H).num_layers(c.layers).bidirectional(true).batch_first(true)));
    out = register_module("out", torch::nn::Linear(2 * H, c.arch == "bigru" ? D : c.latent));
    if (c.arch == "bigru-prior") residual = register_module("residual", torch::nn::Linear(2 * H, D));
    if (c.gate) gate_out = register_module("gate_out", torch::nn::Linear(2 * H, D));
    torch::NoGradGuard ng;
    if (c.gate) {  // starts nearly closed (g = sigmoid(-3) = 0.047): close to the plain base, as ungated
      gate_out->weight.zero_();
      gate_out->bias.fill_(-3.0);
    }
    if (c.arch == "bigru") {  // start as the identity: the correction is learned from zero
      out->weight.zero_();
      out->bias.zero_();
    } else {
      residual->weight.zero_();
      residual->bias.zero_();
    }
  } else {
    throw std::invalid_argument("unknown denoiser architecture '" + c.arch + "' (lstm-sinusoid, mixer, bigru, bigru-prior, gru-stream)");
  }
  if (c.uses_prior_decoder()) {
    if (!source) throw std::invalid_argument(c.arch + " needs a prior (its decoder)");
    VaeConfig vc = source->config();
    if (vc.latent != c.latent || vc.input_dim != D) throw std::invalid_argument("the prior's sizes do not match the denoiser's");
    vae = register_module("vae", Vae(vc));
    torch::NoGradGuard ng;
    auto src = source->named_parameters();
    for (auto& p : vae->named_parameters()) p.value().copy_(src[p.key()]);
    auto srcb = source->named_buffers();
    for (auto& b : vae->named_buffers()) b.value().copy_(srcb[b.key()]);
  }
  if (c.arch == "lstm-sinusoid")
    for (auto& p : vae->parameters()) p.set_requires_grad(false);
}

torch::Tensor DenoiserNetImpl::smooth(const torch::Tensor& x) const {
  const int64_t B = x.size(0), T = x.size(1), D = x.size(2);
  const int64_t R = smoothing.size(2) / 2;
  auto y = x.permute({0, 2, 1}).reshape({B * D, 1, T});
  // Half-sample reflection (d c b a | a b c d | d c b a), as filters/gaussian_filter does; tracks
  // shorter than the kernel radius are first reflected up to it.
  std::vector<int64_t> idx(T + 2 * R);
  for (int64_t i = -R; i < T + R; ++i) {
    int64_t k = i % (2 * T);
    if (k < 0) k += 2 * T;
    idx[i + R] = k < T ? k : 2 * T - 1 - k;
  }
  y = y.index_select(2, torch::tensor(idx, torch::kLong));
  y = torch::conv1d(y, smoothing);
  return y.reshape({B, D, T}).permute({0, 2, 1});
}

void DenoiserNetImpl::set_normalisation(const torch::Tensor& m, const torch::Tensor& s) {
  torch::NoGradGuard ng;
  mean.copy_(m);
  std.copy_(s.clamp_min(0.1));  // a floor at the noise level: near-constant channels must still be correctable
}

std::vector<torch::Tensor> DenoiserNetImpl::decoder_parameters() { return vae ? vae->parameters() : std::vector<torch::Tensor>{}; }

std::vector<torch::Tensor> DenoiserNetImpl::network_parameters() {
  std::vector<torch::Tensor> out;
  for (auto& p : named_parameters())
    if (p.key().rfind("vae.", 0) != 0) out.push_back(p.value());
  return out;
}

std::pair<torch::Tensor, torch::Tensor> DenoiserNetImpl::forward(const torch::Tensor& noisy) {
  const auto x = (noisy - mean) / std;
  const int64_t B = noisy.size(0), T = noisy.size(1);
  if (config_.arch == "lstm-sinusoid") {
    if (T != config_.window) throw std::invalid_argument("lstm-sinusoid takes windows of exactly " + std::to_string(config_.window) + " frames");
    auto h = std::get<0>(lstm->forward(x));  // [B, T, 2H]
    h = torch::elu(h).reshape({B, -1});
    h = torch::elu(fc1->forward(h));
    h = torch::elu(fc2->forward(h));
    const int L = config_.latent, Nh = config_.sinusoid.harmonics;
    const auto p = head->forward(h).reshape({B, L, 2 * Nh + 1});
    const auto a = p.narrow(2, 0, Nh), phi = p.narrow(2, Nh, Nh), b = p.select(2, 2 * Nh);
    const auto z = sinusoid_trajectory(a, phi, b, basis);  // [B, T, L]
    return {vae->decode(z), a.abs().mean()};
  }
  if (config_.arch == "mixer") {
    if (T != config_.window) throw std::invalid_argument("mixer takes windows of exactly " + std::to_string(config_.window) + " frames");
    torch::Tensor base = noisy, in = x;
    if (smoothing.defined()) {
      base = smooth(noisy);
      in = torch::cat({x, (base - mean) / std}, -1);
    }
    auto h = embed->forward(in);  // [B, T, H]
    for (int l = 0; l < config_.layers; ++l) {
      auto y = norms[2 * l]->as<torch::nn::LayerNorm>()->forward(h).transpose(1, 2);  // [B, H, T]
      h = h + time_mlp[l]->as<torch::nn::Sequential>()->forward(y).transpose(1, 2);
      y = norms[2 * l + 1]->as<torch::nn::LayerNorm>()->forward(h);
      h = h + channel_mlp[l]->as<torch::nn::Sequential>()->forward(y);
    }
    return {base + out->forward(h) * std, torch::zeros({}, noisy.options())};
  }
  if (config_.arch == "gru-stream") {
    const int64_t L = config_.lookahead, D = noisy.size(2);
    const auto h = std::get<0>(gru->forward(x));  // [B, T, H]: frame s's state has read frames 0..s
    // Frame s's window: frames s .. s + L, the last frame repeated past the end, and which are real.
    std::vector<int64_t> idx;
    std::vector<float> real;
    idx.reserve(T * (L + 1));
    for (int64_t t = 0; t < T; ++t) {
      for (int64_t k = 0; k <= L; ++k) idx.push_back(std::min<int64_t>(T - 1, t + k));
      for (int64_t k = 1; k <= L; ++k) real.push_back(t + k <= T - 1 ? 1.f : 0.f);
    }
    const auto win = x.index_select(1, torch::tensor(idx, torch::kLong)).reshape({B, T, (L + 1) * D});
    const auto mask = torch::tensor(real).reshape({1, T, L}).expand({B, T, L});
    return {noisy + window_correction(h, win, mask) * std, torch::zeros({}, noisy.options())};
  }
  if (config_.arch == "bigru") {
    if (!smoothing.defined()) return {noisy + out->forward(std::get<0>(gru->forward(x))) * std, torch::zeros({}, noisy.options())};
    const auto base = smooth(noisy);
    std::vector<torch::Tensor> in = {x, (base - mean) / std};
    if (config_.gate) {
      auto step = torch::zeros({B, T, 1}, x.options());
      if (T > 1) {
        const auto d = (x.narrow(1, 1, T - 1) - x.narrow(1, 0, T - 1)).abs().mean(-1, true);  // [B, T-1, 1]
        step = torch::cat({d.narrow(1, 0, 1), d}, 1);  // frame 0 takes the step to frame 1
      }
      in.push_back(torch::log(step + 1e-4));
    }
    const auto h = std::get<0>(gru->forward(torch::cat(in, -1)));
    auto est = config_.gate ? base + torch::sigmoid(gate_out->forward(h)) * (noisy - base) : base;
    return {est + out->forward(h) * std, torch::zeros({}, noisy.options())};
  }
  auto h = std::get<0>(gru->forward(x));  // [B, T, 2H]
  const auto z = out->forward(h);
  return {vae->decode(z) + residual->forward(h) * std, torch::zeros({}, noisy.options())};
}

torch::Tensor DenoiserNetImpl::window_correction(const torch::Tensor& h, const torch::Tensor& win, const torch::Tensor& mask) {
  auto r = out->forward(torch::elu(fc1->forward(torch::cat({h, win, mask}, -1))));
  return skip ? r + skip->forward(win) : r;
}

torch::Tensor DenoiserNetImpl::read_frame(const torch::Tensor& frame, torch::Tensor& state) {
  if (config_.arch != "gru-stream") throw std::logic_error("read_frame: " + config_.arch + " does not stream");
  const auto x = ((frame - mean) / std).reshape({1, 1, -1});
  auto [h, next] = state.defined() ? gru->forward(x, state) : gru->forward(x);
  state = next;
  return h.reshape({-1});
}

torch::Tensor DenoiserNetImpl::estimate_frame(const torch::Tensor& h, const torch::Tensor& window, int available) {
  const int64_t L = config_.lookahead;
  auto real = torch::zeros({L});
  if (available > 1) real.narrow(0, 0, available - 1).fill_(1.f);
  const auto win = ((window - mean) / std).reshape({-1});
  return window_correction(h, win, real) * std;
}

}  // namespace mdn
