#include "mdn/feet/contact_net.hpp"
#include "mdn/feet/contact_net_json.hpp"

#include <cstdlib>
#include <cmath>
#include <fstream>
#include <mutex>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "mdn/feet/contact_features.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/util/install_paths.hpp"

namespace mdn {

Eigen::VectorXf ContactNetwork::logits(const Eigen::MatrixXf& x) const {
  const Eigen::Index T = x.cols();
  Eigen::MatrixXf h = (in_w * x).colwise() + in_b;
  const int half = (kernel - 1) / 2;
  for (size_t l = 0; l < dilations.size(); ++l) {
    const int d = dilations[l];
    Eigen::MatrixXf y = layer_b[l].replicate(1, T);
    for (int j = 0; j < kernel; ++j) {
      const Eigen::Index shift = static_cast<Eigen::Index>(j - half) * d;  // y[t] += w_j h[t + shift]
      const Eigen::Index from = std::max<Eigen::Index>(0, -shift), to = std::min<Eigen::Index>(T, T - shift);
      if (to > from) y.middleCols(from, to - from).noalias() += layer_w[l][j] * h.middleCols(from + shift, to - from);
    }
    h += y.cwiseMax(0.0f);
  }
  return ((out_w * h).array() + out_b).matrix().transpose();
}

Eigen::VectorXf ContactNet::logits(const Eigen::MatrixXf& x) const {
  if (members.size() == 1) return members[0].logits(x);
  Eigen::VectorXf z = Eigen::VectorXf::Zero(x.cols());
  for (const ContactNetwork& m : members) z += m.logits(x);
  return members.empty() ? z : Eigen::VectorXf(z / static_cast<float>(members.size()));
}

namespace {

Eigen::MatrixXf matrix(const nlohmann::json& j, int rows, int cols, const std::string& what) {
  if (!j.is_array() || static_cast<int>(j.size()) != rows) throw std::invalid_argument(what + " should have " + std::to_string(rows) + " rows");
  for (int r = 0; r < rows; ++r)  // before allocating: a file's sizes are only as good as its arrays
    if (!j[r].is_array() || static_cast<int>(j[r].size()) != cols) throw std::invalid_argument(what + " should have " + std::to_string(cols) + " columns");
  Eigen::MatrixXf m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = j[r][c].get<float>();
  return m;
}

Eigen::VectorXf vector(const nlohmann::json& j, int n, const std::string& what) {
  return matrix(nlohmann::json::array({j}), 1, n, what).row(0).transpose();
}

ContactNetwork network(const nlohmann::json& j, int channels, const std::string& where) {
  ContactNetwork n;
  n.hidden = j.at("hidden").get<int>();
  n.kernel = j.at("kernel").get<int>();
  n.dilations = j.at("dilations").get<std::vector<int>>();
  if (n.hidden <= 0 || n.kernel <= 0 || n.kernel % 2 == 0) throw std::invalid_argument(where + "bad hidden or kernel");
  n.in_w = matrix(j.at("in_w"), n.hidden, channels, where + "in_w");
  n.in_b = vector(j.at("in_b"), n.hidden, where + "in_b");
  const auto& layers = j.at("layers");
  if (!layers.is_array() || layers.size() != n.dilations.size()) throw std::invalid_argument(where + "one layer per dilation expected");
  for (size_t l = 0; l < layers.size(); ++l) {
    const std::string name = where + "layer " + std::to_string(l);
    const auto& w = layers[l].at("w");
    if (!w.is_array() || static_cast<int>(w.size()) != n.hidden) throw std::invalid_argument(name + " w should have " + std::to_string(n.hidden) + " outputs");
    std::vector<Eigen::MatrixXf> taps;
    for (int o = 0; o < n.hidden; ++o) {
      const Eigen::MatrixXf io = matrix(w[o], n.hidden, n.kernel, name + " w");
      if (taps.empty()) taps.assign(n.kernel, Eigen::MatrixXf(n.hidden, n.hidden));
      for (int t = 0; t < n.kernel; ++t) taps[t].row(o) = io.col(t).transpose();
    }
    if (n.dilations[l] <= 0) throw std::invalid_argument(name + ": dilation must be positive");
    n.layer_w.push_back(std::move(taps));
    n.layer_b.push_back(vector(layers[l].at("b"), n.hidden, name + " b"));
  }
  n.out_w = vector(j.at("out_w"), n.hidden, where + "out_w").transpose();
  n.out_b = j.at("out_b").get<float>();
  return n;
}

}  // namespace

ContactNet contact_net_from_json(const nlohmann::json& j, const std::string& path) {
  try {
    if (j.value("format", "") != "mdn-contact-net" || j.value("version", 0) != 1) throw std::invalid_argument("not an mdn-contact-net file of version 1");
    ContactNet n;
    n.channels = j.at("channels").get<int>();
    n.fps = j.at("fps").get<double>();
    if (n.channels != kContactFeatures) throw std::invalid_argument("it reads " + std::to_string(n.channels) + " channels, this mdn makes " + std::to_string(kContactFeatures));
    if (n.fps <= 0) throw std::invalid_argument("bad fps");
    if (!j.contains("members")) {
      n.members.push_back(network(j, n.channels, ""));
    } else {
      const auto& members = j.at("members");
      if (!members.is_array() || members.empty()) throw std::invalid_argument("members should be a list of networks");
      for (size_t m = 0; m < members.size(); ++m) n.members.push_back(network(members[m], n.channels, "member " + std::to_string(m) + ": "));
    }
    n.threshold = j.value("threshold", 0.0f);
    if (!std::isfinite(n.threshold)) throw std::invalid_argument("threshold is not a number");
    return n;
  } catch (const std::exception& e) {
    throw InputError(path, std::string("not a contact detector: ") + e.what());
  }
}

nlohmann::json read_contact_net_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the contact detector");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(path, std::string("not a contact detector: ") + e.what());
  }
}

ContactNet read_contact_net(const std::string& path) { return contact_net_from_json(read_contact_net_json(path), path); }

const ContactNet* shipped_contact_net() {
  static std::once_flag once;
  static std::unique_ptr<ContactNet> net;
  std::call_once(once, [] {
    const char* own = std::getenv("MDN_CONTACT_DETECTOR");
    if (own && *own) {
      net = std::make_unique<ContactNet>(read_contact_net(own));  // the user's: a missing file is an error
      return;
    }
    const std::string path = default_models_dir() + "/contact-detector.json";
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) net = std::make_unique<ContactNet>(read_contact_net(path));
  });
  return net.get();
}

}  // namespace mdn
