#include "mdn/train/contact_trainer.hpp"

#include <fmt/format.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>

#include "mdn/core/missing_points.hpp"
#include "mdn/eval/evaluation.hpp"
#include "mdn/eval/keypoint_feet.hpp"
#include "mdn/eval/keypoints_from_motion.hpp"
#include "mdn/eval/protocol.hpp"
#include "mdn/feet/contact_features.hpp"
#include "mdn/feet/contact_net_json.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/noise/keypoint_noise.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/nn/torch_threads.hpp"
#include "mdn/train/checkpoint.hpp"
#include "mdn/util/progress.hpp"
#include "mdn/util/runs.hpp"

namespace mdn {

namespace {

const std::vector<int> kDilations = {1, 2, 4, 8, 1};
constexpr int kKernel = 5;

// The network of feet/contact_net.hpp in LibTorch.
struct ContactTcnImpl : torch::nn::Module {
  torch::nn::Conv1d in{nullptr}, out{nullptr};
  std::vector<torch::nn::Conv1d> layers;
  explicit ContactTcnImpl(int hidden) {
    in = register_module("in", torch::nn::Conv1d(torch::nn::Conv1dOptions(kContactFeatures, hidden, 1)));
    for (size_t l = 0; l < kDilations.size(); ++l) {
      const int d = kDilations[l];
      layers.push_back(register_module("layer" + std::to_string(l),
                                       torch::nn::Conv1d(torch::nn::Conv1dOptions(hidden, hidden, kKernel).padding((kKernel - 1) / 2 * d).dilation(d))));
    }
    out = register_module("out", torch::nn::Conv1d(torch::nn::Conv1dOptions(hidden, 1, 1)));
  }
  torch::Tensor forward(torch::Tensor x) {  // B x C x T -> B x T logits
    auto h = in->forward(x);
    for (auto& l : layers) h = h + torch::relu(l->forward(h));
    return out->forward(h).squeeze(1);
  }
};
TORCH_MODULE(ContactTcn);

// Weights rounded to 7 significant digits (the detector runs in float): half the file.
nlohmann::json to_json(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kDouble).contiguous();
  if (c.dim() == 1) {
    nlohmann::json a = nlohmann::json::array();
    for (int64_t i = 0; i < c.numel(); ++i) a.push_back(std::stod(fmt::format("{:.7g}", c.data_ptr<double>()[i])));
    return a;
  }
  nlohmann::json a = nlohmann::json::array();
  for (int64_t i = 0; i < c.size(0); ++i) a.push_back(to_json(c[i]));
  return a;
}

nlohmann::json net_json(ContactTcn& net, int hidden) {
  nlohmann::json layers = nlohmann::json::array();
  for (auto& l : net->layers) layers.push_back({{"w", to_json(l->weight)}, {"b", to_json(l->bias)}});
  return {{"format", "mdn-contact-net"}, {"version", 1}, {"channels", kContactFeatures}, {"hidden", hidden}, {"kernel", kKernel},
          {"dilations", kDilations}, {"fps", kContactNetFps}, {"in_w", to_json(net->in->weight.squeeze(2))}, {"in_b", to_json(net->in->bias)},
          {"layers", layers}, {"out_w", to_json(net->out->weight.squeeze(2).squeeze(0))}, {"out_b", to_json(net->out->bias)[0]}};
}

struct Folder {
  std::string path;
  SplitClips clips;
  NoiseSpace space;
};

// Features (foot points x channels x 60) and clean contacts (points x 60) of the windows drawn.
struct Batch {
  std::vector<float> x, y;
  long rows = 0;
  void add(const std::vector<Eigen::MatrixXf>& features, const FootContacts& labels) {
    for (size_t k = 0; k < features.size(); ++k) {
      x.insert(x.end(), features[k].data(), features[k].data() + features[k].size());  // column-major: frames x channels in memory
      for (int f = 0; f < labels.frames; ++f) y.push_back(labels.on[k][f]);
      ++rows;
    }
  }
  int frames() const { return rows ? static_cast<int>(y.size() / rows) : 0; }
  torch::Tensor inputs() const {  // rows x channels x frames
    return torch::from_blob(const_cast<float*>(x.data()), {rows, frames(), kContactFeatures}, torch::kFloat).permute({0, 2, 1}).contiguous();
  }
  torch::Tensor targets() const { return torch::from_blob(const_cast<float*>(y.data()), {rows, frames()}, torch::kFloat).clone(); }
};

void add_windows(Batch& b, const Folder& folder, const std::vector<DatasetClip>& clips, int windows, double sigma, unsigned long long seed,
                 bool with_clean, NoiseKind kind = NoiseKind::Gaussian) {
  WindowSetSpec spec;
  spec.windows = windows;
  spec.seed = seed;
  spec.noise.kind = kind;
  spec.noise.sigma = sigma;
  spec.noise.space = folder.space;
  spec.noisy_contacts = false;  // the detector's own inputs are made here
  const WindowSet set = build_window_set(clips, folder.clips.joints, spec);
  if (set.feet.empty()) throw InputError(folder.path, "no legs found in its skeleton: contacts need feet (docs/feet.md)");
  std::vector<int> legs;
  for (const FootPoint& p : set.feet.points) legs.push_back(p.leg);
  for (const EvalWindow& w : set.windows) {
    const UpAxis up = w.clean_contacts.up;
    Motion noisy = w.clean_motion;
    set_body_pose(noisy, set.joints, w.noisy);
    b.add(contact_features(foot_point_positions_mm(noisy, set.feet), legs, up), w.clean_contacts);
    if (with_clean) b.add(contact_features(w.clean_feet_mm, legs, up), w.clean_contacts);
  }
}

// The same from keypoint tracks: h36m-17 (mm) with the estimator noise at `scale`.
void add_keypoint_windows(Batch& b, const std::vector<DatasetClip>& clips, int windows, double scale, unsigned long long seed, bool with_clean) {
  std::vector<Keypoints> tracks;
  std::vector<int> lengths;
  for (const auto& c : clips) {
    tracks.push_back(keypoints_from_motion(c.motion, "h36m-17", c.ref.path));
    lengths.push_back(c.motion.num_frames());
  }
  const KeypointNoiseSpec noise = scaled_keypoint_noise(keypoint_noise_preset("estimator"), scale);
  const auto refs = draw_windows(lengths, 60, windows, seed);
  for (size_t i = 0; i < refs.size(); ++i) {
    const Keypoints clean = tracks[refs[i].clip].slice(refs[i].start, refs[i].start + 60);
    const KeypointFeet feet = clean_feet_of(clean);
    if (feet.empty()) continue;
    Keypoints noisy = noisy_keypoints(clean, noise, 1.0, seed * 1000003ull + 17ull + i);
    std::vector<double> filled;
    fill_missing_points(noisy.data(), filled, noisy.num_frames(), noisy.num_points(), 3);
    std::copy(filled.begin(), filled.end(), noisy.data());
    std::vector<int> legs;
    for (const FootPoint& p : feet.rig.points) legs.push_back(p.leg);
    const UpAxis up = feet.contacts.up;
    b.add(contact_features(foot_point_positions(noisy, feet.rig) * feet.unit_mm, legs, up), feet.contacts);
    if (with_clean) b.add(contact_features(feet.clean_mm, legs, up), feet.contacts);
  }
}

// The decision thresholds tried on the validation windows.
std::vector<float> candidate_thresholds() {
  std::vector<float> t;
  for (int i = -8; i <= 8; ++i) t.push_back(0.125f * static_cast<float>(i));
  return t;
}

// Per threshold, the share of validation point-frames where the detector's logits `z` (rows x
// frames), its decisions cleaned as detect_contacts cleans them (runs and gaps under `min_run`
// frames), agree with the labels.
std::vector<double> agreements(const float* z, const Batch& b, const std::vector<float>& thresholds, int min_run) {
  const int T = b.frames();
  std::vector<long> agree(thresholds.size(), 0);
  std::vector<std::uint8_t> on(T);
  for (long r = 0; r < b.rows; ++r) {
    const float* logits = z + r * T;
    const float* label = b.y.data() + r * T;
    for (size_t i = 0; i < thresholds.size(); ++i) {
      for (int f = 0; f < T; ++f) on[f] = logits[f] > thresholds[i];
      drop_short_runs(on, min_run);
      for (int f = 0; f < T; ++f) agree[i] += on[f] == (label[f] > 0.5f);
    }
  }
  std::vector<double> a;
  for (long n : agree) a.push_back(b.rows ? static_cast<double>(n) / static_cast<double>(b.rows * T) : 1.0);
  return a;
}

// The logits (rows x frames) of a batch.
using BatchLogits = std::function<std::vector<float>(const Batch&)>;

BatchLogits torch_logits(ContactTcn& net) {
  return [&net](const Batch& b) {
    torch::NoGradGuard ng;
    net->eval();
    const torch::Tensor z = net->forward(b.inputs()).contiguous();
    net->train();
    return std::vector<float>(z.data_ptr<float>(), z.data_ptr<float>() + z.numel());
  };
}

BatchLogits detector_logits(const ContactNet& net) {
  return [&net](const Batch& b) {
    const int T = b.frames();
    std::vector<float> z(static_cast<size_t>(b.rows) * T);
    for (long r = 0; r < b.rows; ++r) {
      const Eigen::Map<const Eigen::MatrixXf> x(b.x.data() + r * T * kContactFeatures, kContactFeatures, T);
      Eigen::Map<Eigen::VectorXf>(z.data() + r * T, T) = net.logits(x);
    }
    return z;
  };
}

// The validation windows of every folder (and of their keypoints where trained on keypoints).
struct ValidationSets {
  std::vector<Batch> sets, drift;  // drift: correlated noise, reported beside the objective
  std::vector<std::string> names;
};

ValidationSets validation_sets(const std::vector<Folder>& folders, const ContactTrainOptions& o) {
  ValidationSets v;
  v.sets.resize(folders.size());
  for (size_t i = 0; i < folders.size(); ++i) {
    add_windows(v.sets[i], folders[i], folders[i].clips.validation, o.validation_windows, o.validation_sigma, o.seed * 7919 + 5, false);
    v.names.push_back(folders[i].path);
  }
  v.drift.resize(o.correlated_sigmas.empty() ? 0 : folders.size());
  for (size_t i = 0; i < v.drift.size(); ++i)
    add_windows(v.drift[i], folders[i], folders[i].clips.validation, o.validation_windows, o.validation_sigma, o.seed * 7919 + 7, false,
                NoiseKind::Correlated);
  if (!o.keypoint_scales.empty())
    for (size_t i = 0; i < folders.size(); ++i) {
      v.sets.emplace_back();
      add_keypoint_windows(v.sets.back(), folders[i].clips.validation, o.validation_windows, 1.0, o.seed * 7919 + 11, false);
      v.names.push_back(folders[i].path + " keypoints");
    }
  return v;
}

// A detector's validation: the threshold of the best mean agreement over the sets (ties: nearest
// 0), each set's agreement at it (JSON and a progress line).
struct ValidationScore {
  float threshold = 0;
  double objective = 1;  // 1 - the best mean agreement
  nlohmann::json per_folder = nlohmann::json::array();
  std::string line;
};

ValidationScore score(const BatchLogits& logits, const ValidationSets& v, int min_run) {
  const std::vector<float> thresholds = candidate_thresholds();
  std::vector<std::vector<double>> per_threshold;
  for (const Batch& b : v.sets) per_threshold.push_back(agreements(logits(b).data(), b, thresholds, min_run));
  size_t best_t = 0;
  double best_mean = -1;
  for (size_t t = 0; t < thresholds.size(); ++t) {
    double mean = 0;
    for (const auto& a : per_threshold) mean += a[t] / static_cast<double>(per_threshold.size());
    if (mean > best_mean + 1e-12 || (std::abs(mean - best_mean) <= 1e-12 && std::abs(thresholds[t]) < std::abs(thresholds[best_t]))) best_mean = mean, best_t = t;
  }
  ValidationScore s;
  s.threshold = thresholds[best_t];
  s.objective = 1 - best_mean;
  for (size_t i = 0; i < v.sets.size(); ++i) {
    s.per_folder.push_back({{"folder", v.names[i]}, {"val_agreement", per_threshold[i][best_t]}});
    s.line += fmt::format("  {} {:.2f}%", std::filesystem::path(v.names[i]).filename().string(), 100 * per_threshold[i][best_t]);
  }
  for (size_t i = 0; i < v.drift.size(); ++i) {
    const double a = agreements(logits(v.drift[i]).data(), v.drift[i], {s.threshold}, min_run)[0];
    s.per_folder.push_back({{"folder", v.names[i] + " correlated"}, {"val_agreement", a}});
    s.line += fmt::format("  {} correlated {:.2f}%", std::filesystem::path(v.names[i]).filename().string(), 100 * a);
  }
  s.line += fmt::format("  (threshold {:g})", s.threshold);
  return s;
}

std::vector<Folder> read_folders(const ContactTrainOptions& o) {
  std::vector<Folder> folders;
  for (const auto& d : o.data) {
    Folder f;
    f.path = d;
    f.clips = load_split_clips(d, true, o.quiet);
    if (f.clips.train.empty() || f.clips.validation.empty()) throw InputError(d, "needs training and validation clips");
    f.space = evaluation_noise_space(f.clips, "auto");
    folders.push_back(std::move(f));
  }
  return folders;
}

}  // namespace

ContactTrainResult train_contact_detector(const ContactTrainOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.data.empty()) throw InputError("--data", "give at least one folder of clips");
  if (o.out.empty()) throw InputError("--out", "give the file to write the detector to");
  if (o.epochs < 1 || o.windows < 1 || o.batch < 1 || o.hidden < 1) throw InputError("--epochs", "epochs, windows, batch and hidden must be positive");
  const auto require_positive = [](const std::vector<double>& values, const char* flag, const char* what) {
    for (double v : values)
      if (!(v > 0)) throw InputError(flag, fmt::format("expected {} above 0, found {}", what, v));
  };
  require_positive(o.keypoint_scales, "--keypoint-scales", "scales");
  require_positive(o.correlated_sigmas, "--correlated-sigmas", "levels");
  set_torch_threads(o.threads);
  torch::manual_seed(o.seed);
  const std::vector<Folder> folders = read_folders(o);
  const ValidationSets validation = validation_sets(folders, o);
  const int min_run = min_run_frames(ContactOptions{}, kContactNetFps);
  ContactTcn net(o.hidden);
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(o.lr));
  const std::string ckpt = !o.checkpoints.empty() ? o.checkpoints : std::filesystem::path(o.out).replace_extension(".ckpt").string();
  std::mt19937_64 rng(o.seed);
  TrainingRun run;
  if (o.resume) run.resume(ckpt, *net, opt, rng, o.quiet);
  constexpr long kTicks = 1000;  // per epoch, for a smooth ETA
  Progress bar("train-contacts", kTicks * o.epochs, o.quiet);
  if (!o.quiet) {
    int64_t n = 0;
    for (auto& p : net->parameters()) n += p.numel();
    bar.log(fmt::format("train-contacts: {} parameters, {} folders, {} windows per folder and noise level ({} levels) per epoch, batch {}", n,
                        folders.size(), o.windows, o.sigmas.size() + o.correlated_sigmas.size(), o.batch));
  }
  for (int epoch = run.start_epoch; epoch < o.epochs; ++epoch) {
    Batch train;
    for (size_t i = 0; i < folders.size(); ++i)
      for (size_t s = 0; s < o.sigmas.size(); ++s)
        add_windows(train, folders[i], folders[i].clips.train, o.windows, o.sigmas[s], (o.seed * 1000 + epoch) * 1000 + i * 31 + s, true);
    for (size_t i = 0; i < folders.size(); ++i)
      for (size_t s = 0; s < o.correlated_sigmas.size(); ++s)
        add_windows(train, folders[i], folders[i].clips.train, o.windows, o.correlated_sigmas[s], (o.seed * 1000 + epoch) * 1000 + i * 31 + 200 + s, false,
                    NoiseKind::Correlated);
    for (size_t i = 0; i < folders.size(); ++i)
      for (size_t s = 0; s < o.keypoint_scales.size(); ++s)
        add_keypoint_windows(train, folders[i].clips.train, o.windows, o.keypoint_scales[s], (o.seed * 1000 + epoch) * 1000 + i * 31 + 500 + s, true);
    const torch::Tensor X = train.inputs(), Y = train.targets();
    const int64_t N = X.size(0), steps = (N + o.batch - 1) / o.batch;
    const torch::Tensor perm = torch::randperm(N, torch::kLong);
    double loss_sum = 0;
    for (int64_t s = 0; s < steps; ++s) {
      const double progress = (static_cast<double>(epoch) + static_cast<double>(s) / steps) / o.epochs;
      opt.param_groups()[0].options().set_lr(o.lr * (progress < 0.05 ? progress / 0.05 : 0.5 * (1 + std::cos(M_PI * (progress - 0.05) / 0.95))));
      const auto idx = perm.slice(0, s * o.batch, std::min(N, (s + 1) * o.batch));
      const auto loss = torch::binary_cross_entropy_with_logits(net->forward(X.index_select(0, idx)), Y.index_select(0, idx));
      opt.zero_grad();
      loss.backward();
      opt.step();
      loss_sum += loss.item<double>();
      if (s % 50 == 0) bar.update(kTicks * epoch + kTicks * s / steps, fmt::format("epoch {} step {}/{} loss {:.4f}", epoch + 1, s + 1, steps, loss_sum / (s + 1)));
    }
    const ValidationScore v = score(torch_logits(net), validation, min_run);
    const double objective = v.objective;
    const bool improved = run.record(epoch, objective);
    const double seconds = run.seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.history.push_back({{"epoch", epoch + 1}, {"loss", loss_sum / steps}, {"val_objective", objective}, {"validation", v.per_folder}});
    bar.update(kTicks * (epoch + 1));
    bar.log(fmt::format("epoch {:3d}  loss {:.4f}  | val agreement{}{}", epoch + 1, loss_sum / steps, v.line, improved ? " *" : ""));
    if (improved) {
      nlohmann::json j = net_json(net, o.hidden);
      j["threshold"] = v.threshold;
      j["training"] = {{"command", o.command_line}, {"epochs", o.epochs}, {"best_epoch", run.best_epoch}, {"windows", o.windows}, {"sigmas", o.sigmas}, {"correlated_sigmas", o.correlated_sigmas},
                       {"keypoint_scales", o.keypoint_scales},
                       {"batch", o.batch}, {"lr", o.lr}, {"seed", o.seed}, {"data", o.data}, {"validation", v.per_folder},
                       {"validation_sigma", o.validation_sigma}, {"validation_windows", o.validation_windows}, {"training_seconds", seconds}};
      write_file_atomically(o.out, j.dump() + "\n");
    }
    std::string why;
    const bool stop = run.end_epoch(ckpt, epoch, seconds, rng, *net, opt, o.patience, o.stop_after, &why);
    if (!why.empty()) bar.log(why);
    if (stop) break;
  }
  bar.finish();
  ContactTrainResult r;
  r.epochs_run = run.run_epochs;
  r.best_epoch = run.best_epoch;
  r.best_agreement = 1 - run.best;
  r.history = run.history;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

ContactEnsembleResult ensemble_contact_detectors(const ContactTrainOptions& o, const std::vector<std::string>& members) {
  if (members.size() < 2) throw InputError("--ensemble", "give at least two detector files to join");
  if (o.data.empty()) throw InputError("--data", "give at least one folder of clips (the validation windows that choose the threshold)");
  if (o.out.empty()) throw InputError("--out", "give the file to write the detector to");
  std::error_code ec;  // a member that does not exist is named by read_contact_net below
  for (const auto& m : members)
    if (std::filesystem::exists(o.out, ec) && std::filesystem::equivalent(m, o.out, ec)) throw InputError(o.out, "is one of the members; write the ensemble elsewhere");
  ContactNet joined;
  nlohmann::json networks = nlohmann::json::array(), trainings = nlohmann::json::array();
  for (const auto& m : members) {
    nlohmann::json j = read_contact_net_json(m);
    const ContactNet one = contact_net_from_json(j, m);
    if (one.members.size() != 1) throw InputError(m, "is an ensemble already; join its members' own files");
    if (!joined.members.empty() && one.fps != joined.fps) throw InputError(m, fmt::format("runs at {:g} fps, the first member at {:g}", one.fps, joined.fps));
    joined.channels = one.channels;
    joined.fps = one.fps;
    joined.members.push_back(one.members[0]);
    trainings.push_back(j.value("training", nlohmann::json::object()));
    for (const char* k : {"format", "version", "channels", "fps", "threshold", "training"}) j.erase(k);
    networks.push_back(std::move(j));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const ValidationSets validation = validation_sets(read_folders(o), o);
  const ValidationScore v = score(detector_logits(joined), validation, min_run_frames(ContactOptions{}, kContactNetFps));
  nlohmann::json j = {{"format", "mdn-contact-net"}, {"version", 1}, {"channels", joined.channels}, {"fps", joined.fps}, {"threshold", v.threshold},
                      {"members", networks}};
  j["training"] = {{"command", o.command_line}, {"ensemble", members}, {"members", trainings}, {"data", o.data}, {"validation", v.per_folder},
                   {"validation_sigma", o.validation_sigma}, {"validation_windows", o.validation_windows}, {"seed", o.seed},
                   {"keypoint_scales", o.keypoint_scales}, {"correlated_sigmas", o.correlated_sigmas}};
  write_file_atomically(o.out, j.dump() + "\n");
  ContactEnsembleResult r;
  r.agreement = 1 - v.objective;
  r.threshold = v.threshold;
  r.line = v.line;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace mdn
