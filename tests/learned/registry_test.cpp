// Registries are objects, not process state (denoise/registry.hpp): two registries with different
// models folders in one process each make their own folder's models, through their own caches.
#include <gtest/gtest.h>

#include <filesystem>

#include "mdn/learned/register_learned.hpp"
#include "mdn/nn/denoiser_model.hpp"
#include "support/test_support.hpp"
#include "support/torch_models.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(MethodRegistry, TwoRegistriesWithDifferentModelFoldersEachGetTheirOwnModels) {
  const std::string a = temp_dir("models_a"), b = temp_dir("models_b"), none = temp_dir("models_none");
  save_model(a + "/mdn-denoiser.pt", 1);
  save_model(b + "/mdn-denoiser.pt", 2, 30);
  const MethodRegistry ra = standard_registry(a), rb = standard_registry(b), rn = standard_registry(none);
  EXPECT_EQ(ra.default_method(), "mdn-denoiser");
  EXPECT_EQ(rb.default_method(), "mdn-denoiser");
  EXPECT_EQ(rn.default_method(), "laplacian");  // no model there: the best classical filter
  EXPECT_FALSE(rn.available("mdn-denoiser"));

  const auto ma = ra.make("mdn-denoiser"), mb = rb.make("mdn-denoiser");
  EXPECT_EQ(ma->requirements().window, 20);
  EXPECT_EQ(mb->requirements().window, 30);
  PoseMatrix x(50, 9);
  for (int t = 0; t < 50; ++t)
    for (int d = 0; d < 9; ++d) x(t, d) = 0.4 * std::sin(0.13 * t + d);
  TrackInfo info;
  const PoseMatrix ya = ma->denoise(x, info), yb = mb->denoise(x, info);
  // Each is its own folder's model, as loading that file directly gives.
  EXPECT_LT((ya - DenoiserModel::load(a + "/mdn-denoiser.pt").denoise(x)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((yb - DenoiserModel::load(b + "/mdn-denoiser.pt").denoise(x)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((ya - yb).cwiseAbs().maxCoeff(), 1e-3);
  // Each cache holds its own model once, however many methods are made from it.
  const auto again = ra.make("mdn-denoiser");
  EXPECT_EQ(ra.cache().size(), 1u);
  EXPECT_EQ(rb.cache().size(), 1u);
  EXPECT_EQ(rn.cache().size(), 0u);
  // A model file replaced on disk is seen by a new registry, not by the one that loaded it.
  std::filesystem::copy_file(b + "/mdn-denoiser.pt", a + "/mdn-denoiser.pt", std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(b + "/mdn-denoiser.json", a + "/mdn-denoiser.json", std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(ra.make("mdn-denoiser")->requirements().window, 20);
  EXPECT_EQ(standard_registry(a).make("mdn-denoiser")->requirements().window, 30);
}
