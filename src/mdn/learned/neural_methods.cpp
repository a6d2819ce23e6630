// The neural denoisers as methods: "mdn-denoiser" (the best shipped model, the default of
// `mdn denoise`), "lstm-sinusoid" (the paper's model, shipped), and "neural" (any model file
// trained by `mdn train-denoiser`, given with --model). Each runs on its model's body joints at
// its model's rate, in windows of its model's length (nn/denoiser_model.hpp); "mdn-agnostic" and any
// model file whose sidecar says "agnostic" run on whatever skeleton the clip has (nn/agnostic_model.hpp).
// "mdn-keypoints" (and any model file whose sidecar's domain is "keypoints") is the same network
// over keypoint tracks: any layout, 2D or 3D, at the clip's own rate.
#include "mdn/io/input_error.hpp"
#include "mdn/learned/agnostic_stream.hpp"
#include "mdn/learned/neural_stream.hpp"
#include "mdn/learned/prior_cache.hpp"
#include "mdn/learned/register_learned.hpp"

namespace mdn {

namespace {

class NeuralMethod : public Method {
 public:
  NeuralMethod(std::string name, std::shared_ptr<const DenoiserModel> m) : name_(std::move(name)), model_(std::move(m)) {
    req_.kinds = {ClipKind::Rotations};
    req_.any_channels = false;
    req_.joints = model_->body_joint_names();
    req_.fps = model_->fps;
    req_.window = model_->config().window;
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  void run(const TrackView& noisy, TrackSpan out, const TrackInfo&) const override { out = model_->denoise(Track(noisy)); }
  Track run_track(const Track& noisy, const TrackInfo&) const override { return model_->denoise(noisy); }

 private:
  std::string name_;
  std::shared_ptr<const DenoiserModel> model_;
  MethodRequirements req_;
};

// The skeleton-agnostic model: any skeleton's body joints, given by the track's description.
class AgnosticMethod : public Method {
 public:
  AgnosticMethod(std::string name, std::shared_ptr<const AgnosticModel> m) : name_(std::move(name)), model_(std::move(m)) {
    req_.kinds = {ClipKind::Rotations};
    req_.any_channels = false;
    req_.fps = model_->config().fps;
    req_.window = model_->config().window;
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  void run(const TrackView& noisy, TrackSpan out, const TrackInfo& info) const override { out = run_track(Track(noisy), info); }
  Track run_track(const Track& noisy, const TrackInfo& info) const override {
    if (!info.skeleton || info.joints.empty())
      throw InputError(info.name, name_ + " needs the clip's skeleton and body joints (a body-pose track of a known skeleton)");
    return model_->denoise(noisy, *info.skeleton, info.joints);
  }

 private:
  std::string name_;
  std::shared_ptr<const AgnosticModel> model_;
  MethodRequirements req_;
};

// The keypoint model: any layout's coordinates, given by the track's description.
class KeypointNetMethod : public Method {
 public:
  KeypointNetMethod(std::string name, std::shared_ptr<const AgnosticModel> m) : name_(std::move(name)), model_(std::move(m)) {
    req_.kinds = {ClipKind::Keypoints};
    req_.window = model_->config().window;
    const auto& side = model_->sidecar;
    if (side.contains("default_layouts")) req_.default_layouts = side.at("default_layouts").get<std::vector<std::string>>();
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  void run(const TrackView& noisy, TrackSpan out, const TrackInfo& info) const override { out = run_track(Track(noisy), info); }
  Track run_track(const Track& noisy, const TrackInfo& info) const override {
    if (info.kind != TrackKind::Coordinates || !info.layout)
      throw InputError(info.name, name_ + " denoises keypoint tracks (coordinates of a layout), not this track");
    return model_->denoise_keypoints(noisy, *info.layout);
  }

 private:
  std::string name_;
  std::shared_ptr<const AgnosticModel> model_;
  MethodRequirements req_;
};

std::unique_ptr<Method> trained_method(const std::string& name, const std::string& path, const ModelStore& store) {
  if (AgnosticModel::is_agnostic(path)) {
    auto model = shared_agnostic(path, store);
    if (model->keypoints) return std::make_unique<KeypointNetMethod>(name, std::move(model));
    if (const int L = model->config().stream_lookahead; L >= 0) return make_agnostic_stream_method(name, std::move(model), L, path);
    return std::make_unique<AgnosticMethod>(name, std::move(model));
  }
  auto model = shared_denoiser(path, store);
  if (model->config().arch == "gru-stream") return make_neural_stream_method(name, model, model->config().lookahead);
  return std::make_unique<NeuralMethod>(name, std::move(model));
}

}  // namespace

void register_neural_methods(MethodRegistry& r) {
  for (const std::string name : {"mdn-denoiser", "lstm-sinusoid", "mdn-agnostic"}) {
    MethodInfo info{name, "neural",
                    name == "mdn-denoiser"    ? "The best shipped neural denoiser for the CMU skeleton (models/mdn-denoiser.pt; see docs/models.md)"
                    : name == "mdn-agnostic" ? "The skeleton-agnostic neural denoiser: any skeleton, any joint names and frames (models/mdn-agnostic.pt)"
                                             : "The paper's denoiser: BiLSTM, sinusoid head, frozen VAE decoder (models/lstm-sinusoid.pt)",
                    {}, {}, [name](const MethodSpec&, const MethodContext&, const ModelStore& store) {
                      return trained_method(name, store.models_dir + "/" + name + ".pt", store);
                    }};
    info.shipped_model = name + ".pt";
    info.repairs_outliers = name != "lstm-sinusoid";
    r.add(std::move(info));
  }
  MethodInfo keypoints{"mdn-keypoints", "neural",
                       "The learned keypoint denoiser: pose-estimator keypoints of any layout, 2D or 3D, at the clip's rate "
                       "(models/mdn-keypoints.pt; see docs/models.md)",
                       {}, {}, [](const MethodSpec&, const MethodContext&, const ModelStore& store) {
                         return trained_method("mdn-keypoints", store.models_dir + "/mdn-keypoints.pt", store);
                       }};
  keypoints.shipped_model = "mdn-keypoints.pt";
  r.add(std::move(keypoints));
  MethodInfo stream{"mdn-stream", "neural",
                    "The learned streaming denoiser for the CMU skeleton: frame t out once frame t + lookahead is in "
                    "(models/mdn-stream-L<k>.pt, the largest k <= lookahead; see docs/streaming.md)",
                    {{"lookahead", "2"}}, {}, [](const MethodSpec& s, const MethodContext&, const ModelStore& store) -> std::unique_ptr<Method> {
                      const int lookahead = s.integer("lookahead", 2);
                      if (lookahead < 0 || lookahead > 120) throw std::invalid_argument("method 'mdn-stream': lookahead must be in 0..120 frames");
                      int use = -1;
                      for (const int k : shipped_stream_lookaheads(store.models_dir))
                        if (k <= lookahead) use = k;
                      if (use < 0) throw InputError(store.models_dir, "holds no streaming model (mdn-stream-L<k>.pt) for a lookahead of at most " + std::to_string(lookahead));
                      return make_neural_stream_method("mdn-stream:lookahead=" + std::to_string(lookahead),
                                                       shared_denoiser(store.models_dir + "/" + stream_model_file(use), store), lookahead);
                    }};
  stream.shipped_model = stream_model_file(0);
  for (const int k : shipped_stream_lookaheads(r.models_dir()))
    if (k > 0) stream.other_models.push_back(stream_model_file(k));
  r.add(std::move(stream));
  MethodInfo agnostic_stream{
      "mdn-agnostic-stream", "neural",
      "The learned streaming denoiser for any skeleton: frame t out once frame t + lookahead is in (models/mdn-agnostic-stream.pt, "
      "or --model; see docs/streaming.md)",
      {{"lookahead", "2"}}, {}, [](const MethodSpec& s, const MethodContext& c, const ModelStore& store) -> std::unique_ptr<Method> {
        const int lookahead = s.integer("lookahead", 2);
        if (lookahead < 0 || lookahead > 120) throw std::invalid_argument("method 'mdn-agnostic-stream': lookahead must be in 0..120 frames");
        const std::string path = c.model.empty() ? store.models_dir + "/mdn-agnostic-stream.pt" : c.model;
        return make_agnostic_stream_method("mdn-agnostic-stream:lookahead=" + std::to_string(lookahead), shared_agnostic(path, store), lookahead, path);
      }};
  agnostic_stream.shipped_model = "mdn-agnostic-stream.pt";
  r.add(std::move(agnostic_stream));
  r.add({"neural", "neural", "A model trained by `mdn train-denoiser`, given with --model PATH", {}, {},
         [](const MethodSpec&, const MethodContext& c, const ModelStore& store) {
           if (c.model.empty()) throw std::invalid_argument("method 'neural' needs --model PATH");
           return trained_method("neural:" + c.model, c.model, store);
         }});
}

}  // namespace mdn
