#include "mdn/learned/agnostic_stream.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "mdn/core/rotation.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/nn/joint_graph.hpp"

namespace mdn {

namespace {

class AgnosticStream : public Stream {
 public:
  AgnosticStream(std::shared_ptr<const AgnosticModel> model, JointGraph graph, int channels, int lookahead)
      : model_(std::move(model)), graph_(std::move(graph)), C_(channels), L_(lookahead),
        l_(std::min(lookahead, model_->config().stream_lookahead)), T_(model_->config().window), last_(Eigen::VectorXd::Zero(channels)) {}

  int channels() const override { return C_; }
  int lookahead() const override { return L_; }

  bool push(const double* in, double* out) override {
    Eigen::VectorXd row(C_);
    for (int c = 0; c < C_; ++c) row[c] = std::isnan(in[c]) ? last_[c] : in[c];
    last_ = row;
    frames_.push_back(std::move(row));
    if (static_cast<int>(frames_.size()) > T_) frames_.pop_front();
    ++pushed_;
    if (pushed_ > l_) estimate_from_window({l_});
    return hand_out(out, L_ - l_);
  }

  bool flush(double* out) override {
    if (!flushed_) {
      flushed_ = true;
      std::vector<int> back;  // the frames not yet estimated: l_ - 1 .. 0 frames before the last
      for (long k = std::min<long>(l_, pushed_) - 1; k >= 0; --k) back.push_back(static_cast<int>(k));
      if (!back.empty()) estimate_from_window(back);
    }
    return hand_out(out, 0);
  }

  void reset() override {
    frames_.clear();
    ready_.clear();
    last_.setZero();
    pushed_ = 0;
    flushed_ = false;
  }

 private:
  std::shared_ptr<const AgnosticModel> model_;
  JointGraph graph_;
  int C_, L_, l_, T_;
  Eigen::VectorXd last_;
  std::deque<Eigen::VectorXd> frames_;  // the last T pushed, oldest first
  std::deque<Eigen::VectorXd> ready_;   // estimates not yet handed out, oldest first
  long pushed_ = 0;
  bool flushed_ = false;

  // The estimates of the frames `back[i]` frames before the newest, from the window ending at it.
  void estimate_from_window(const std::vector<int>& back) {
    const int have = static_cast<int>(frames_.size()), pad = T_ - have;
    PoseMatrix w(T_, C_);
    for (int t = 0; t < T_; ++t) w.row(t) = frames_[std::max(0, t - pad)].transpose();
    torch::NoGradGuard ng;
    AgnosticNet net = model_->net;
    const auto q = net->denoise({w}, graph_).to(torch::kDouble).contiguous();  // [1, T, K, 4]
    const auto a = q.accessor<double, 4>();
    for (int k : back) {
      const int t = T_ - 1 - k;
      Eigen::VectorXd est(C_);
      for (int j = 0; j < C_ / 3; ++j) {
        const Quat e(a[0][t][j][0], a[0][t][j][1], a[0][t][j][2], a[0][t][j][3]);
        est.segment<3>(3 * j) = axis_angle_near(e.normalized(), w.block<1, 3>(t, 3 * j).transpose());
      }
      ready_.push_back(std::move(est));
    }
  }

  bool hand_out(double* out, int hold) {
    if (static_cast<int>(ready_.size()) <= hold) return false;
    std::copy(ready_.front().data(), ready_.front().data() + C_, out);
    ready_.pop_front();
    return true;
  }
};

class AgnosticStreamMethod : public Method {
 public:
  AgnosticStreamMethod(std::string name, std::shared_ptr<const AgnosticModel> m, int lookahead) : name_(std::move(name)), model_(std::move(m)) {
    req_.kinds = {ClipKind::Rotations};
    req_.any_channels = false;
    req_.fps = model_->config().fps;
    req_.lookahead = lookahead;
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  std::unique_ptr<Stream> make_stream(const TrackInfo& info, int channels) const override {
    if (!info.skeleton || info.joints.empty())
      throw InputError(info.name, name_ + " needs the clip's skeleton and body joints (a body-pose track of a known skeleton)");
    if (channels != 3 * static_cast<int>(info.joints.size()))
      throw InputError(info.name, name_ + " streams 3 values per body joint (" + std::to_string(3 * info.joints.size()) + "), not " + std::to_string(channels));
    return std::make_unique<AgnosticStream>(model_, JointGraph::of(*info.skeleton, info.joints), channels, req_.lookahead);
  }

 private:
  std::string name_;
  std::shared_ptr<const AgnosticModel> model_;
  MethodRequirements req_;
};

}  // namespace

std::unique_ptr<Method> make_agnostic_stream_method(std::string name, std::shared_ptr<const AgnosticModel> model, int lookahead,
                                                    const std::string& model_path) {
  if (model->config().stream_lookahead < 0)
    throw InputError(model_path, "was not trained for streams (mdn train-denoiser --arch graph --stream); it needs the whole clip");
  if (lookahead < 0) throw InputError(model_path, "a negative lookahead");
  return std::make_unique<AgnosticStreamMethod>(std::move(name), std::move(model), lookahead);
}

}  // namespace mdn
