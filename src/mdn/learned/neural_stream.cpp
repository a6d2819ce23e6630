#include "mdn/learned/neural_stream.hpp"

#include <cmath>
#include <deque>
#include <filesystem>

#include "mdn/io/input_error.hpp"

namespace mdn {

namespace {

class NeuralStream : public Stream {
 public:
  NeuralStream(std::shared_ptr<const DenoiserModel> model, int lookahead)
      : model_(std::move(model)), own_(model_->config().lookahead), lookahead_(lookahead), d_(model_->config().input_dim) {
    reset();
  }
  int channels() const override { return d_; }
  int lookahead() const override { return lookahead_; }

  bool push(const double* in, double* out) override {
    Eigen::VectorXd frame(d_);
    for (int c = 0; c < d_; ++c) frame[c] = std::isfinite(in[c]) ? in[c] : last_[c];
    last_ = frame;
    if (window_) {
      bases_.push_back(frame);
      if (static_cast<int>(bases_.size()) > own_ + 1) bases_.pop_front();
      read(frame);
      if (++pushed_ > own_) held_.push_back(bases_.front() + estimate(0, own_ + 1));
      return pop_if(lookahead_ - own_, out);
    }
    if (bases_.empty()) bases_.assign(own_ + 1, frame);  // frame 0 stands in for the frames before it
    bases_.push_back(frame);
    bases_.pop_front();
    corrections_ = step();
    if (++pushed_ > own_) held_.push_back(bases_.front() + corrections_.row(0).transpose());
    return pop_if(lookahead_ - own_, out);
  }

  bool flush(double* out) override {
    if (!flushed_) {  // the frames the model still holds: the later corrections of its last step
      flushed_ = true;
      const int m = static_cast<int>(std::min<long>(own_, pushed_));
      if (window_) {
        const int R = static_cast<int>(bases_.size());  // frames pushed_ - R .. pushed_ - 1
        for (int i = R - m; i < R; ++i) held_.push_back(bases_[i] + estimate(i, R - i));
      } else {
        for (int k = own_ + 1 - m; k <= own_; ++k) held_.push_back(bases_[k] + corrections_.row(k).transpose());
      }
    }
    return pop_if(0, out);
  }

  void reset() override {
    states_.assign(model_->members.size(), torch::Tensor());
    read_.assign(model_->members.size(), {});
    bases_.clear();
    held_.clear();
    pushed_ = 0;
    flushed_ = false;
    last_ = to_vector(model_->members.front()->mean);
  }

 private:
  std::shared_ptr<const DenoiserModel> model_;
  int own_, lookahead_, d_;
  bool window_ = model_->config().window_head;
  std::vector<torch::Tensor> states_;
  std::vector<std::deque<torch::Tensor>> read_;  // window head: per member, the states after the frames of bases_
  std::deque<Eigen::VectorXd> bases_, held_;
  Eigen::MatrixXd corrections_;
  Eigen::VectorXd last_;
  long pushed_ = 0;
  bool flushed_ = false;

  static Eigen::VectorXd to_vector(const torch::Tensor& t) {
    const auto c = t.to(torch::kDouble).contiguous();
    return Eigen::Map<const Eigen::VectorXd>(c.data_ptr<double>(), c.numel());
  }

  static torch::Tensor to_tensor(const Eigen::VectorXd& v) {
    return torch::from_blob(const_cast<double*>(v.data()), {v.size()}, torch::kDouble).to(torch::kFloat32);
  }

  // Window head: every member reads the frame.
  void read(const Eigen::VectorXd& frame) {
    torch::NoGradGuard ng;
    const auto x = to_tensor(frame).reshape({1, -1});
    for (size_t i = 0; i < states_.size(); ++i) {
      DenoiserNet net = model_->members[i];
      read_[i].push_back(net->read_frame(x, states_[i]));
      if (static_cast<int>(read_[i].size()) > own_ + 1) read_[i].pop_front();
    }
  }

  // Window head: the members' correction of frame bases_[i], averaged, from the `available`
  // frames bases_[i] .. (the last repeated past them).
  Eigen::VectorXd estimate(int i, int available) {
    torch::NoGradGuard ng;
    auto window = torch::empty({own_ + 1, d_});
    for (int k = 0; k <= own_; ++k) window[k].copy_(to_tensor(bases_[i + std::min(k, available - 1)]));
    torch::Tensor sum;
    for (size_t m = 0; m < states_.size(); ++m) {
      DenoiserNet net = model_->members[m];
      const auto y = net->estimate_frame(read_[m][i], window, available);
      sum = sum.defined() ? sum + y : y;
    }
    if (states_.size() > 1) sum = sum / static_cast<double>(states_.size());
    return to_vector(sum);
  }

  // The members' corrections [own + 1, D] of the frames in `bases_`, averaged.
  Eigen::MatrixXd step() {
    torch::NoGradGuard ng;
    auto x = torch::empty({own_ + 1, d_});
    for (int k = 0; k <= own_; ++k)
      x[k].copy_(torch::from_blob(const_cast<double*>(bases_[k].data()), {d_}, torch::kDouble).to(torch::kFloat32));
    torch::Tensor sum;
    for (size_t i = 0; i < states_.size(); ++i) {
      DenoiserNet net = model_->members[i];
      const auto y = net->step(x, states_[i]);
      sum = sum.defined() ? sum + y : y;
    }
    if (states_.size() > 1) sum = sum / static_cast<double>(states_.size());
    const auto c = sum.to(torch::kDouble).contiguous();  // row-major [own + 1, D]
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(c.data_ptr<double>(), c.size(0), c.size(1));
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
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  std::unique_ptr<Stream> make_stream(const TrackInfo& info, int channels) const override {
    if (channels != model_->config().input_dim)
      throw InputError(info.name, name_ + " streams " + std::to_string(model_->config().input_dim) + " body-pose values per frame, not " +
                                      std::to_string(channels));
    return std::make_unique<NeuralStream>(model_, req_.lookahead);
  }

 private:
  std::string name_;
  std::shared_ptr<const DenoiserModel> model_;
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
