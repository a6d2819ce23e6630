#include "mdn/nn/vae.hpp"

namespace mdn {

namespace {
torch::nn::Functional lrelu() { return torch::nn::Functional(torch::leaky_relu, 0.01); }
}  // namespace

ResidualBlockImpl::ResidualBlockImpl(int width) { fc = register_module("fc", torch::nn::Linear(width, width)); }

torch::Tensor ResidualBlockImpl::forward(const torch::Tensor& x) { return x + torch::leaky_relu(fc->forward(x), 0.01); }

nlohmann::json VaeConfig::to_json() const {
  return {{"input_dim", input_dim}, {"latent", latent}, {"hidden", hidden}, {"blocks", blocks}, {"linear_path", linear_path}};
}

VaeConfig VaeConfig::from_json(const nlohmann::json& j) {
  VaeConfig c;
  c.input_dim = j.at("input_dim").get<int>();
  c.latent = j.at("latent").get<int>();
  c.hidden = j.at("hidden").get<int>();
  c.blocks = j.at("blocks").get<int>();
  c.linear_path = j.at("linear_path").get<bool>();
  if (c.input_dim < 1 || c.input_dim > 65536 || c.latent < 1 || c.latent > 4096 || c.hidden < 1 || c.hidden > 65536 || c.blocks < 0 || c.blocks > 64)
    throw std::invalid_argument("prior configuration out of range");
  return c;
}

VaeImpl::VaeImpl(const VaeConfig& c) : config_(c) {
  const int H = c.hidden, H2 = std::max(1, c.hidden / 2);
  enc = torch::nn::Sequential(torch::nn::Linear(c.input_dim, H2), lrelu(), torch::nn::Linear(H2, H), lrelu(),
                              torch::nn::Linear(H, H), lrelu());
  for (int b = 0; b < c.blocks; ++b) enc->push_back(ResidualBlock(H));
  dec = torch::nn::Sequential(torch::nn::Linear(c.latent, H2), lrelu(), torch::nn::Linear(H2, H), lrelu(),
                              torch::nn::Linear(H, H), lrelu());
  for (int b = 0; b < c.blocks; ++b) dec->push_back(ResidualBlock(H));
  register_module("enc", enc);
  register_module("dec", dec);
  enc_out = register_module("enc_out", torch::nn::Linear(H, 2 * c.latent));
  dec_out = register_module("dec_out", torch::nn::Linear(H, c.input_dim));
  if (c.linear_path) {
    enc_linear = register_module("enc_linear", torch::nn::Linear(torch::nn::LinearOptions(c.input_dim, c.latent).bias(false)));
    dec_linear = register_module("dec_linear", torch::nn::Linear(torch::nn::LinearOptions(c.latent, c.input_dim).bias(false)));
  }
  mean = register_buffer("mean", torch::zeros({c.input_dim}));
  scale = register_buffer("scale", torch::ones({1}));
}

std::pair<torch::Tensor, torch::Tensor> VaeImpl::encode(const torch::Tensor& pose) {
  const auto x = (pose - mean) / scale;
  auto h = enc_out->forward(enc->forward(x));
  auto mu = h.narrow(-1, 0, config_.latent);
  auto logvar = h.narrow(-1, config_.latent, config_.latent);
  if (config_.linear_path) mu = mu + enc_linear->forward(x);
  return {mu, logvar};
}

torch::Tensor VaeImpl::decode(const torch::Tensor& z) {
  auto x = dec_out->forward(dec->forward(z));
  if (config_.linear_path) x = x + dec_linear->forward(z);
  return x * scale + mean;
}

std::pair<torch::Tensor, torch::Tensor> VaeImpl::decode_with_jacobian(const torch::Tensor& z) {
  torch::NoGradGuard ng;
  const int64_t T = z.size(0), L = z.size(1);
  auto h = z;
  // Tangents as rows, [T, L directions, width]: each layer is then one large matrix product.
  auto tan = torch::eye(L, z.options()).unsqueeze(0).expand({T, L, L});
  auto lrelu_mask = [](const torch::Tensor& pre) { return torch::where(pre > 0, torch::ones_like(pre), torch::full_like(pre, 0.01)); };
  torch::Tensor pre;
  for (const auto& child : dec->children()) {
    if (auto* lin = child->as<torch::nn::Linear>()) {
      pre = lin->forward(h);
      h = pre;
      tan = torch::matmul(tan, lin->weight.t());
    } else if (auto* block = child->as<ResidualBlock>()) {
      auto fc = block->linear();
      const auto p = fc->forward(h);
      tan = tan + lrelu_mask(p).unsqueeze(1) * torch::matmul(tan, fc->weight.t());
      h = h + torch::leaky_relu(p, 0.01);
    } else {  // the only functional layers of the decoder are leaky ReLUs after a Linear
      tan = lrelu_mask(pre).unsqueeze(1) * tan;
      h = torch::leaky_relu(h, 0.01);
    }
  }
  auto x = dec_out->forward(h);
  auto J = torch::matmul(tan, dec_out->weight.t()).transpose(1, 2);  // [T, D, L]
  if (config_.linear_path) {
    x = x + dec_linear->forward(z);
    J = J + dec_linear->weight.unsqueeze(0);
  }
  return {x * scale + mean, (J * scale).contiguous()};
}

void VaeImpl::initialise(const torch::Tensor& m, double s, const torch::Tensor& encoder, const torch::Tensor& decoder) {
  torch::NoGradGuard ng;
  mean.copy_(m);
  scale.fill_(s);
  if (!config_.linear_path) return;
  // The networks see (pose - mean) / s and produce the same scaled space.
  enc_linear->weight.copy_(encoder * s);
  dec_linear->weight.copy_(decoder / s);
  enc_out->weight.zero_();
  enc_out->bias.zero_();
  enc_out->bias.narrow(0, config_.latent, config_.latent).fill_(std::log(1e-2));
  dec_out->weight.zero_();
  dec_out->bias.zero_();
}

}  // namespace mdn
