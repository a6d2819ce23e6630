#include "mdn/learned/neural_stream.hpp"

#include <cmath>
#include <deque>
#include <filesystem>

#include "mdn/data/mirror.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

namespace {

Eigen::VectorXd to_vector(const torch::Tensor& t) {
  const auto c = t.to(torch::kDouble).contiguous();
  return Eigen::Map<const Eigen::VectorXd>(c.data_ptr<double>(), c.numel());
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMatrix to_row_matrix(const torch::Tensor& t) {
  const auto c = t.to(torch::kDouble).contiguous();
  return Eigen::Map<const RowMatrix>(c.data_ptr<double>(), c.size(0), c.numel() / std::max<int64_t>(1, c.size(0)));
}

// One member's network for a stream, in Eigen: a push is a few small matrix products, where
// LibTorch would spend most of its time dispatching them. The same arithmetic as
// DenoiserNetImpl::forward (nn/denoiser_nets.hpp), in doubles: GRU gates r, z, n in PyTorch's
// order and formula, the window head's MLP with ELU, the skip filter.
struct StreamNet {
  struct Layer {
    RowMatrix w_ih, w_hh;
    Eigen::VectorXd b_ih, b_hh;
  };
  std::vector<Layer> layers;
  RowMatrix fc1, out, skip;
  Eigen::VectorXd fc1_b, out_b, mean, std;
  int H = 0, L = 0, D = 0;

  explicit StreamNet(const DenoiserNetImpl& net) {
    const auto& c = net.config();
    H = c.hidden, L = c.lookahead, D = c.input_dim;
    auto p = net.named_parameters();
    for (int l = 0; l < c.layers; ++l) {
      const std::string k = std::to_string(l);
      layers.push_back({to_row_matrix(p["gru.weight_ih_l" + k]), to_row_matrix(p["gru.weight_hh_l" + k]), to_vector(p["gru.bias_ih_l" + k]),
                        to_vector(p["gru.bias_hh_l" + k])});
    }
    fc1 = to_row_matrix(p["fc1.weight"]);
    fc1_b = to_vector(p["fc1.bias"]);
    out = to_row_matrix(p["out.weight"]);
    out_b = to_vector(p["out.bias"]);
    if (c.skip) skip = to_row_matrix(p["skip.weight"]);
    mean = to_vector(net.mean);
    std = to_vector(net.std);
  }

  static Eigen::VectorXd sigmoid(const Eigen::VectorXd& v) { return (1.0 + (-v.array()).exp()).inverse().matrix(); }

  // The state after `frame` (raw units) from `state` (per layer; empty: zeros).
  void read(const Eigen::VectorXd& frame, std::vector<Eigen::VectorXd>& state) const {
    if (state.empty()) state.assign(layers.size(), Eigen::VectorXd::Zero(H));
    Eigen::VectorXd x = ((frame - mean).array() / std.array()).matrix();
    for (size_t l = 0; l < layers.size(); ++l) {
      const Layer& w = layers[l];
      const Eigen::VectorXd gi = w.w_ih * x + w.b_ih, gh = w.w_hh * state[l] + w.b_hh;
      const Eigen::VectorXd r = sigmoid(gi.head(H) + gh.head(H)), z = sigmoid(gi.segment(H, H) + gh.segment(H, H));
      const Eigen::VectorXd n = (gi.tail(H).array() + r.array() * gh.tail(H).array()).tanh().matrix();
      state[l] = ((1.0 - z.array()) * n.array() + z.array() * state[l].array()).matrix();
      x = state[l];
    }
  }

  // The correction (raw units) of frame s from h (the last layer's state after it) and the
  // window of frames s .. s + L (raw units), of which the first `available` are real.
  Eigen::VectorXd correct(const Eigen::VectorXd& h, const std::vector<const Eigen::VectorXd*>& window, int available) const {
    Eigen::VectorXd feat(H + (L + 1) * D + L), win((L + 1) * D);
    for (int k = 0; k <= L; ++k) win.segment(k * D, D) = ((*window[k] - mean).array() / std.array()).matrix();
    feat << h, win, Eigen::VectorXd::Zero(L);
    for (int k = 1; k < available && k <= L; ++k) feat[H + (L + 1) * D + k - 1] = 1.0;
    Eigen::VectorXd a = fc1 * feat + fc1_b;
    a = a.unaryExpr([](double v) { return v > 0 ? v : std::expm1(v); });
    Eigen::VectorXd y = out * a + out_b;
    if (skip.size()) y += skip * win;
    return (y.array() * std.array()).matrix();
  }
};

class NeuralStream : public Stream {
 public:
  NeuralStream(std::shared_ptr<const DenoiserModel> model, std::shared_ptr<const std::vector<StreamNet>> nets, int lookahead)
      : model_(std::move(model)), nets_(std::move(nets)), own_(model_->config().lookahead), lookahead_(lookahead), d_(model_->config().input_dim) {
    if (model_->tta) mirror_ = find_mirror(model_->skeleton, model_->body_joints);
    reset();
  }
  int channels() const override { return d_; }
  int lookahead() const override { return lookahead_; }

  bool push(const double* in, double* out) override {
    Eigen::VectorXd frame(d_);
    for (int c = 0; c < d_; ++c) frame[c] = std::isfinite(in[c]) ? in[c] : last_[c];
    last_ = frame;
    for (size_t l = 0; l < lanes_.size(); ++l) read(lanes_[l], l == 0 ? frame : mirrored(frame));
    if (++pushed_ > own_) held_.push_back(estimate(0, own_ + 1));
    return pop_if(lookahead_ - own_, out);
  }

  bool flush(double* out) override {
    if (!flushed_) {  // the frames the model still holds: their windows end with the stream
      flushed_ = true;
      const int m = static_cast<int>(std::min<long>(own_, pushed_));
      const int R = static_cast<int>(lanes_.front().frames.size());  // frames pushed_ - R .. pushed_ - 1
      for (int i = R - m; i < R; ++i) held_.push_back(estimate(i, R - i));
    }
    return pop_if(0, out);
  }

  void reset() override {
    lanes_.assign(mirror_.valid ? 2 : 1, Lane{});
    for (Lane& lane : lanes_) {
      lane.states.assign(nets_->size(), {});
      lane.read.assign(nets_->size(), {});
    }
    held_.clear();
    pushed_ = 0;
    flushed_ = false;
    last_ = to_vector(model_->members.front()->mean);
  }

 private:
  // One way of reading the stream: as it comes, or mirrored (test-time augmentation, as the
  // offline models do; time reversal cannot stream). Per member the GRU state, and the states
  // after the last lookahead + 1 frames.
  struct Lane {
    std::vector<std::vector<Eigen::VectorXd>> states;  // per member, per layer
    std::vector<std::deque<Eigen::VectorXd>> read;
    std::deque<Eigen::VectorXd> frames;
  };

  std::shared_ptr<const DenoiserModel> model_;
  std::shared_ptr<const std::vector<StreamNet>> nets_;
  int own_, lookahead_, d_;
  Mirror mirror_;
  std::vector<Lane> lanes_;
  std::deque<Eigen::VectorXd> held_;
  Eigen::VectorXd last_;
  long pushed_ = 0;
  bool flushed_ = false;

  Eigen::VectorXd mirrored(const Eigen::VectorXd& v) const {
    return mirror_pose(PoseMatrix(v.transpose()), mirror_).row(0).transpose();  // its own inverse
  }

  void read(Lane& lane, const Eigen::VectorXd& frame) const {
    lane.frames.push_back(frame);
    if (static_cast<int>(lane.frames.size()) > own_ + 1) lane.frames.pop_front();
    for (size_t m = 0; m < nets_->size(); ++m) {
      (*nets_)[m].read(frame, lane.states[m]);
      lane.read[m].push_back(lane.states[m].back());
      if (static_cast<int>(lane.read[m].size()) > own_ + 1) lane.read[m].pop_front();
    }
  }

  // The estimate of the frame at ring position i, from the `available` frames from it on (the
  // last one repeated past them): every lane's and member's, mapped back and averaged.
  Eigen::VectorXd estimate(int i, int available) const {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(d_);
    std::vector<const Eigen::VectorXd*> window(own_ + 1);
    for (size_t l = 0; l < lanes_.size(); ++l) {
      const Lane& lane = lanes_[l];
      for (int k = 0; k <= own_; ++k) window[k] = &lane.frames[i + std::min(k, available - 1)];
      Eigen::VectorXd correction = Eigen::VectorXd::Zero(d_);
      for (size_t m = 0; m < nets_->size(); ++m) correction += (*nets_)[m].correct(lane.read[m][i], window, available);
      const Eigen::VectorXd est = lane.frames[i] + correction / static_cast<double>(nets_->size());
      sum += l == 0 ? est : mirrored(est);
    }
    return sum / static_cast<double>(lanes_.size());
  }

  bool pop_if(int keep, double* out) {
    if (static_cast<int>(held_.size()) <= keep) return false;
    Eigen::Map<Eigen::VectorXd>(out, d_) = held_.front();
    held_.pop_front();
    return true;
  }
};

class NeuralStreamMethod : public Method {
 public:
  NeuralStreamMethod(std::string name, std::shared_ptr<const DenoiserModel> m, int lookahead)
      : name_(std::move(name)), model_(std::move(m)) {
    req_.kinds = {ClipKind::Rotations};
    req_.any_channels = false;
    req_.joints = model_->body_joint_names();
    req_.fps = model_->fps;
    req_.lookahead = lookahead;
    auto nets = std::make_shared<std::vector<StreamNet>>();
    for (const auto& member : model_->members) nets->emplace_back(*member);
    nets_ = std::move(nets);
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  std::unique_ptr<Stream> make_stream(const TrackInfo& info, int channels) const override {
    if (channels != model_->config().input_dim)
      throw InputError(info.name, name_ + " streams " + std::to_string(model_->config().input_dim) + " body-pose values per frame, not " +
                                      std::to_string(channels));
    return std::make_unique<NeuralStream>(model_, nets_, req_.lookahead);
  }

 private:
  std::string name_;
  std::shared_ptr<const DenoiserModel> model_;
  std::shared_ptr<const std::vector<StreamNet>> nets_;
  MethodRequirements req_;
};

}  // namespace

std::string stream_model_file(int lookahead) { return "mdn-stream-L" + std::to_string(lookahead) + ".pt"; }

std::vector<int> shipped_stream_lookaheads(const std::string& models_dir) {
  std::vector<int> found;
  std::error_code ec;
  for (int k = 0; k <= 64; ++k)
    if (std::filesystem::exists(std::filesystem::path(models_dir) / stream_model_file(k), ec)) found.push_back(k);
  return found;
}

std::unique_ptr<Method> make_neural_stream_method(std::string name, std::shared_ptr<const DenoiserModel> model, int lookahead) {
  const auto& c = model->config();
  if (c.arch != "gru-stream") throw InputError(name, "is a " + c.arch + " model, not a streaming one (gru-stream)");
  if (lookahead < c.lookahead)
    throw InputError(name, "reads " + std::to_string(c.lookahead) + " frames ahead, more than the lookahead " + std::to_string(lookahead));
  return std::make_unique<NeuralStreamMethod>(std::move(name), std::move(model), lookahead);
}

}  // namespace mdn
