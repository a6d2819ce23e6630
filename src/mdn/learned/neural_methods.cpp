// The neural denoisers as methods: "mdn-denoiser" (the best shipped model, the default of
// `mdn denoise`), "lstm-sinusoid" (the paper's model, shipped), and "neural" (any model file
// trained by `mdn train-denoiser`, given with --model).
#include <map>
#include <mutex>

#include "mdn/learned/register_learned.hpp"
#include "mdn/nn/denoiser_model.hpp"

namespace mdn {

namespace {

std::shared_ptr<const DenoiserModel> shared_model(const std::string& path) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const DenoiserModel>> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  auto m = std::make_shared<const DenoiserModel>(DenoiserModel::load(path));
  cache[path] = m;
  return m;
}

class NeuralMethod : public Denoiser {
 public:
  NeuralMethod(std::string name, std::shared_ptr<const DenoiserModel> m) : name_(std::move(name)), model_(std::move(m)) {}
  std::string name() const override { return name_; }
  std::vector<std::string> required_joints() const override { return model_->body_joint_names(); }
  double required_fps() const override { return model_->fps; }
  int window_frames() const override { return model_->config().window; }
  PoseMatrix denoise(const PoseMatrix& noisy, double) override {
    if (noisy.cols() != model_->config().input_dim)
      throw std::invalid_argument(name_ + ": the pose has " + std::to_string(noisy.cols()) + " values per frame, the model expects " +
                                  std::to_string(model_->config().input_dim));
    return model_->denoise(noisy);
  }

 private:
  std::string name_;
  std::shared_ptr<const DenoiserModel> model_;
};

}  // namespace

void register_neural_methods(MethodRegistry& r) {
  for (const std::string name : {"mdn-denoiser", "lstm-sinusoid"}) {
    r.add({name, "neural",
           name == "mdn-denoiser" ? "The best shipped neural denoiser (models/mdn-denoiser.pt; see docs/models.md)"
                                  : "The paper's denoiser: BiLSTM, sinusoid head, frozen VAE decoder (models/lstm-sinusoid.pt)",
           {}, {}, [name](const MethodSpec&, const MethodContext& c) {
             return std::make_unique<NeuralMethod>(name, shared_model(c.models_dir + "/" + name + ".pt"));
           }});
  }
  r.add({"neural", "neural", "A model trained by `mdn train-denoiser`, given with --model PATH", {}, {},
         [](const MethodSpec&, const MethodContext& c) {
           if (c.model.empty()) throw std::invalid_argument("method 'neural' needs --model PATH");
           return std::make_unique<NeuralMethod>("neural:" + c.model, shared_model(c.model));
         }});
}

}  // namespace mdn
