// Test helpers that need LibTorch: small denoiser models with random weights on the test chain.
#pragma once

#include <string>
#include <vector>

namespace mdn::test {

/// A bigru denoiser on the 4-joint chain (`body` joints, 3 values each), random weights from
/// `seed`, windows of `window` frames, saved as `path` and its sidecar.
void save_model(const std::string& path, int seed, int window = 20, std::vector<int> body = {1, 2, 3});

}  // namespace mdn::test
