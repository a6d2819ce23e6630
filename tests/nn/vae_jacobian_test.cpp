// The decoder's forward-mode Jacobian equals autograd's, column by column.
#include <gtest/gtest.h>

#include "mdn/nn/vae.hpp"

using namespace mdn;

TEST(VaeJacobian, MatchesAutogradOnARandomDecoder) {
  torch::manual_seed(5);
  VaeConfig c;
  c.input_dim = 12;
  c.latent = 5;
  c.hidden = 32;
  c.blocks = 2;
  c.linear_path = true;
  Vae vae(c);
  {
    torch::NoGradGuard ng;
    for (auto& p : vae->parameters()) p.normal_(0, 0.3);  // weights large enough that many units are negative
    vae->mean.normal_();
    vae->scale.fill_(1.7);
  }
  const auto z = torch::randn({7, 5});
  const auto [x, J] = vae->decode_with_jacobian(z);
  ASSERT_EQ(J.sizes(), (std::vector<int64_t>{7, 12, 5}));
  EXPECT_TRUE(torch::allclose(x, vae->decode(z), 1e-5, 1e-5));
  for (int d = 0; d < 12; ++d) {
    auto zz = z.clone().set_requires_grad(true);
    vae->decode(zz).select(1, d).sum().backward();  // frames are independent: row t of the gradient is dx_t[d]/dz_t
    EXPECT_TRUE(torch::allclose(zz.grad(), J.select(1, d), 1e-4, 1e-5)) << "output " << d;
  }
}
