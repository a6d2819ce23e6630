#include "mdn/train/agnostic_trainer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <random>

#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/nn/agnostic_model.hpp"
#include "mdn/nn/prior.hpp"
#include "mdn/nn/torch_fk.hpp"
#include "mdn/nn/torch_rotations.hpp"
#include "mdn/nn/torch_threads.hpp"
#include "mdn/train/checkpoint.hpp"
#include "mdn/train/graph_training.hpp"
#include "mdn/train/data_parallel.hpp"
#include "mdn/data/pose_cache.hpp"
#include "mdn/train/training_windows.hpp"
#include "mdn/util/progress.hpp"

namespace mdn {

namespace {

// One training folder with everything its steps need.
struct Source {
  Source(std::string f, PoseCache d) : folder(std::move(f)), data(std::move(d)) {}
  std::string folder;
  PoseCache data;
  std::vector<int> validation;
  TorchFk fk;
  JointGraph graph;
  Mirror mirror;
  std::unique_ptr<WindowSampler> sampler;
  NoiseSpace space = NoiseSpace::AxisAngle;
  long frames = 0;
  CanonicalWindows vnoisy;  // the fixed validation set
  torch::Tensor vclean_q, vpos;
};

torch::Tensor windows_tensor(const std::vector<PoseMatrix>& ws) {  // [B, T, K, 3]
  const int64_t B = static_cast<int64_t>(ws.size()), T = ws[0].rows(), K = ws[0].cols() / 3;
  auto t = torch::empty({B, T, K, 3});
  for (int64_t b = 0; b < B; ++b) t[b].copy_(to_tensor(ws[b]).reshape({T, K, 3}));
  return t;
}

torch::Tensor second_difference(const torch::Tensor& p) {  // [B, T, ...] -> [B, T-2, ...]
  const int64_t T = p.size(1);
  return p.narrow(1, 2, T - 2) - 2 * p.narrow(1, 1, T - 2) + p.narrow(1, 0, T - 2);
}

struct Losses {
  torch::Tensor rot, pos, acc, positions;
};

// q_hat: estimates [B, T, k, 4] of the joints `kept` (graph indices) of a source whose clean
// rotations are clean_q [B, T, K, 4] and clean positions clean_pos.
Losses losses(const Source& s, const torch::Tensor& q_hat, const torch::Tensor& kept, const torch::Tensor& clean_q, const torch::Tensor& clean_pos,
              const std::string& pos_loss) {
  Losses l;
  const auto ck = clean_q.index_select(2, kept);
  l.rot = (4.0 / 3.0) * (1 - (q_hat * ck).sum(-1).pow(2)).mean();
  auto R = quat_to_matrix(clean_q).index_copy(2, kept, quat_to_matrix(q_hat));
  l.positions = s.fk.positions_from_rotations(R);
  const auto d = l.positions - clean_pos;
  l.pos = pos_loss == "mpjpe" ? (d.pow(2).sum(-1) + 1e-10).sqrt().mean() : d.pow(2).mean();
  l.acc = (second_difference(l.positions) - second_difference(clean_pos)).pow(2).mean();
  return l;
}

struct ValFigures {
  double mse = 0, mpjpe_mm = 0, accel = 0, objective = 0;
};

ValFigures validate(AgnosticNet& net, const Source& s, const DenoiserTrainOptions& o) {
  torch::NoGradGuard ng;
  net->eval();
  const auto all = torch::arange(s.graph.size, torch::kLong);
  auto q = rotations_in(s.vnoisy, net->forward(s.vnoisy, s.graph));
  if (const int L = net->config().stream_lookahead; L >= 0) q = stream_estimates(q, L + 1);
  const Losses l = losses(s, q, all, s.vclean_q, s.vpos, o.pos_loss);
  ValFigures v;
  v.mse = l.rot.item<double>();
  v.mpjpe_mm = 1000 * (l.positions - s.vpos).norm(2, {-1}).mean().item<double>();
  v.accel = 1000 * (second_difference(l.positions) - second_difference(s.vpos)).norm(2, {-1}).mean().item<double>();
  v.objective = v.mse + o.w_pos * l.pos.item<double>() + o.w_acc * l.acc.item<double>();
  net->train();
  return v;
}

// On the heap: the sampler keeps a reference to the source's clips.
// T: the network's window; `stream_lookahead` >= 0 draws samples of T + 2 frames (nn/agnostic_net.hpp).
std::unique_ptr<Source> load_source(const std::string& folder, const DenoiserTrainOptions& o, int T, int stream_lookahead, bool quiet) {
  const int drawn = stream_lookahead >= 0 ? T + 2 : T;
  auto owned = std::make_unique<Source>(folder, PoseCache::open(folder, DatasetOptions{}, nullptr, o.cache.empty() ? default_pose_cache_dir() : o.cache, quiet));
  Source& s = *owned;
  s.validation = s.data.of_split(Split::Validation);
  if (s.validation.empty()) throw InputError(folder, "no clip falls in the validation split");
  s.fk = TorchFk(s.data.skeleton(), s.data.body_joints(), s.data.fixed_rotations());
  s.graph = JointGraph::of(s.data.skeleton(), s.data.body_joints());
  s.mirror = find_mirror(s.data.skeleton(), s.data.body_joints());
  s.sampler = std::make_unique<WindowSampler>(s.data, drawn, o.augment ? &s.mirror : nullptr);
  {
    std::vector<PoseMatrix> sampled;  // the rows default_noise_space samples, read alone
    for (int c : s.data.of_split(Split::Train)) {
      const int64_t rows = s.data.clips()[c].rows, stride = std::max<int64_t>(1, rows / 200);
      PoseMatrix p((rows + stride - 1) / stride, s.data.cols());
      for (int64_t f = 0, k = 0; f < rows; f += stride, ++k) p.row(k) = s.data.read(c, f, 1);
      sampled.push_back(std::move(p));
    }
    s.space = default_noise_space(sampled);
  }
  s.frames = s.sampler->frames();
  std::vector<int> lengths;
  for (int c : s.validation) lengths.push_back(static_cast<int>(s.data.clips()[c].rows));
  const auto refs = draw_windows(lengths, drawn, 100, 12345);
  if (refs.empty()) throw InputError(folder, "no validation clip is as long as the window");
  std::vector<PoseMatrix> clean, noisy;
  for (size_t i = 0; i < refs.size(); ++i) {
    PoseMatrix w = s.data.read(s.validation[refs[i].clip], refs[i].start, drawn);
    make_axis_angle_continuous(w);
    clean.push_back(w);
    std::mt19937_64 vr(777 + i);
    NoiseSpec n;
    n.space = s.space;
    add_noise(w, s.data.fps(), n, vr);
    if (stream_lookahead >= 0 && i % 2 == 1) {  // as in training: every other sample starts a stream
      start_stream_at(w, 1 + static_cast<int>((i * 7919) % static_cast<size_t>(T - stream_lookahead - 1)));
    }
    noisy.push_back(w);
  }
  s.vnoisy = canonical_windows(stream_lookahead >= 0 ? stream_windows(noisy, T) : noisy);
  torch::NoGradGuard ng;
  s.vclean_q = quat_from_axis_angle(windows_tensor(clean));
  if (stream_lookahead >= 0) s.vclean_q = stream_targets(s.vclean_q, stream_lookahead + 1);
  s.vpos = s.fk.positions_from_rotations(quat_to_matrix(s.vclean_q));
  return owned;
}

}  // namespace

DenoiserTrainResult train_agnostic_denoiser(const DenoiserTrainOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  set_torch_threads(o.threads);
  torch::manual_seed(o.seed);
  std::mt19937_64 rng(o.seed * 7919 + 1);
  if (o.data.empty()) throw InputError("--data", "name at least one folder");
  if (o.optimizer != "adam") throw InputError("--optimizer", "the graph denoiser trains with adam");
  if (o.sigma_draw != "uniform" && o.sigma_draw != "log") throw InputError("--sigma-draw", "expected uniform or log, found '" + o.sigma_draw + "'");
  if (o.sigma_draw == "log" && !(o.sigma_min > 0)) throw InputError("--sigma-min", "must be positive with --sigma-draw log");
  if (o.pos_loss != "mse" && o.pos_loss != "mpjpe") throw InputError("--pos-loss", "expected mse or mpjpe, found '" + o.pos_loss + "'");
  if (o.noise != "mixture" && o.noise != "gaussian") throw InputError("--noise", "expected mixture or gaussian, found '" + o.noise + "'");
  if (o.mixture_jitter != "uniform" && o.mixture_jitter != "log" && o.mixture_jitter != "none")
    throw InputError("--mixture-jitter", "expected uniform, log or none, found '" + o.mixture_jitter + "'");
  if (o.epochs < 1 || o.steps < 1 || o.batch < 1) throw InputError("--epochs/--steps/--batch", "must be positive");
  const DistributedOptions dist = resolve_distributed(o.distributed);
  const auto [first_window, end_window] = batch_slice(o.batch, dist);
  DataParallel dp(dist);
  const bool quiet = o.quiet || !dp.is_root();
  NoiseDraw base;
  base.noise = o.noise;
  base.sigma_draw = o.sigma_draw;
  base.mixture_jitter = o.mixture_jitter;
  base.sigma_min = o.sigma_min;
  base.gaussian_share = o.gaussian_share;
  base.others = mixture_kinds(o.mixture_noises);

  std::optional<AgnosticModel> init;
  AgnosticNetConfig cfg = graph_net_config(o, false, init);
  cfg.stream_lookahead = o.stream ? o.net.lookahead : -1;
  if (o.stream && o.net.lookahead + 3 > cfg.window) throw InputError("--lookahead", "a stream model's lookahead must be at most the window minus 3");
  const int N = cfg.stream_lookahead + 1;  // stream: the positions trained, from each window's end
  std::vector<std::unique_ptr<Source>> sources;
  for (const auto& f : o.data) sources.push_back(load_source(f, o, cfg.window, cfg.stream_lookahead, quiet));
  std::vector<double> pick_weights;
  for (const auto& s : sources) pick_weights.push_back(std::sqrt(static_cast<double>(s->frames)));

  AgnosticNet net(cfg);
  if (init) copy_weights(init->net, net);
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(o.lr).weight_decay(o.weight_decay));

  const std::string ckpt = !o.checkpoints.empty() ? o.checkpoints : std::filesystem::path(o.out).replace_extension(".ckpt").string();
  TrainingRun run;
  run.writes = dp.is_root();
  if (o.resume) run.resume(ckpt, *net, opt, rng, quiet);
  dp.check_start(run.start_epoch, *net);

  Progress bar("train-denoiser", static_cast<long>(o.epochs) * o.steps, quiet);
  if (!quiet) {
    int64_t n = 0;
    for (auto& p : net->parameters()) n += p.numel();
    std::string what;
    for (const auto& s : sources)
      what += fmt::format("{}{}: {} joints, {} training clips, noise on {}", what.empty() ? "" : "; ", s->folder, s->graph.size, s->data.of_split(Split::Train).size(),
                          noise_space_name(s->space));
    bar.log(fmt::format("train-denoiser: graph ({} parameters{}{}), windows of {} frames, batch {}, {} steps/epoch; {}", n,
                        N > 0 ? fmt::format(", for streams of lookahead 0..{}", N - 1) : "", init ? ", from " + o.init : "", cfg.window, o.batch,
                        o.steps, what) +
            (dp.size() > 1 ? fmt::format("; {} ranks of {} windows", dp.size(), end_window - first_window) : ""));
  }
  net->train();
  std::uniform_real_distribution<double> u(0, 1);
  for (int epoch = run.start_epoch; epoch < o.epochs; ++epoch) {
    const double progress = static_cast<double>(epoch) / o.epochs;
    const double sigma_hi = o.curriculum > 0 ? o.sigma_start + (o.sigma_max - o.sigma_start) * std::min(1.0, progress / o.curriculum) : o.sigma_max;
    const double factor = o.schedule == "cosine" ? 0.02 + 0.98 * 0.5 * (1 + std::cos(M_PI * progress)) : 1.0;
    opt.param_groups()[0].options().set_lr(o.lr * factor);
    double s_loss = 0, s_rot = 0, s_pos = 0, s_acc = 0;
    for (int step = 0; step < o.steps; ++step) {
      std::mt19937_64 step_rng = window_rng(o.seed, epoch, step, -1);  // what every rank draws alike: the source, the leaves dropped
      const Source& s = *sources[std::discrete_distribution<int>(pick_weights.begin(), pick_weights.end())(step_rng)];
      NoiseDraw draw = base;
      draw.space = s.space;
      std::vector<PoseMatrix> clean, noisy;
      for (int b = first_window; b < end_window; ++b) {
        std::mt19937_64 wr = window_rng(o.seed, epoch, step, b);
        PoseMatrix w = s.sampler->draw(wr);
        clean.push_back(w);
        corrupt_window(w, s.data.fps(), draw, sigma_hi, wr);
        // The start of a stream, the frames before its first repeating it: half the samples, as a
        // stream's first T frames and every window of the streaming evaluation (60 frames) are.
        if (N > 0 && u(wr) < 0.5) {
          start_stream_at(w, 1 + static_cast<int>(u(wr) * (cfg.window - N)));
        }
        noisy.push_back(std::move(w));
      }
      // Leaf dropping: the graph of the joints kept.
      std::vector<int> kept(s.graph.size);
      for (int k = 0; k < s.graph.size; ++k) kept[k] = k;
      if (o.augment && u(step_rng) < 0.25 && s.graph.leaves.size() > 1) {
        std::vector<int> leaves = s.graph.leaves;
        std::shuffle(leaves.begin(), leaves.end(), step_rng);
        const int drop = 1 + static_cast<int>(u(step_rng) * std::min<size_t>(3, leaves.size() - 1));
        for (int i = 0; i < drop; ++i) kept.erase(std::find(kept.begin(), kept.end(), leaves[i]));
      }
      std::vector<int> kept_joints;
      for (int k : kept) kept_joints.push_back(s.data.body_joints()[k]);
      const JointGraph graph = kept.size() == static_cast<size_t>(s.graph.size) ? s.graph : JointGraph::of(s.data.skeleton(), kept_joints);
      const auto kept_t = torch::tensor(std::vector<int64_t>(kept.begin(), kept.end()), torch::kLong);
      torch::Tensor clean_q, clean_pos;
      {
        torch::NoGradGuard ng;
        clean_q = quat_from_axis_angle(windows_tensor(clean));
        if (N > 0) clean_q = stream_targets(clean_q, N);
        clean_pos = s.fk.positions_from_rotations(quat_to_matrix(clean_q));
      }
      if (kept.size() != static_cast<size_t>(s.graph.size))
        for (auto& w : noisy) {
          PoseMatrix sub(w.rows(), 3 * static_cast<Eigen::Index>(kept.size()));
          for (size_t i = 0; i < kept.size(); ++i) sub.middleCols(3 * i, 3) = w.middleCols(3 * kept[i], 3);
          w = std::move(sub);
        }
      const CanonicalWindows c = canonical_windows(N > 0 ? stream_windows(noisy, cfg.window) : noisy);
      auto q_hat = rotations_in(c, net->forward(c, graph));
      if (N > 0) q_hat = stream_estimates(q_hat, N);
      const Losses l = losses(s, q_hat, kept_t, clean_q, clean_pos, o.pos_loss);
      auto loss = l.rot + o.w_pos * l.pos + o.w_acc * l.acc;
      opt.zero_grad();
      loss.backward();
      dp.average_gradients(net->parameters());
      torch::nn::utils::clip_grad_norm_(net->parameters(), 10.0);
      opt.step();
      s_loss += loss.item<double>();
      s_rot += l.rot.item<double>();
      s_pos += l.pos.item<double>();
      s_acc += l.acc.item<double>();
      bar.update(static_cast<long>(epoch) * o.steps + step + 1,
                 fmt::format("epoch {} loss {:.4g} rot {:.3g} sigma<={:.2f}", epoch + 1, s_loss / (step + 1), s_rot / (step + 1), sigma_hi));
    }
    dp.average({&s_loss, &s_rot, &s_pos, &s_acc});  // the epoch means over every rank's windows
    dp.check_parameters(*net, epoch);
    double objective = 0;
    nlohmann::json per_folder = nlohmann::json::array();
    std::string line;
    for (const auto& sp : sources) {
      const Source& s = *sp;
      const ValFigures v = validate(net, s, o);
      objective += v.objective / static_cast<double>(sources.size());
      per_folder.push_back({{"folder", s.folder}, {"val_mse", v.mse}, {"val_mpjpe_mm", v.mpjpe_mm}, {"val_accel", v.accel}, {"val_objective", v.objective}});
      line += fmt::format("  {} mse {:.5f} mpjpe {:.1f} accel {:.2f}", std::filesystem::path(s.folder).filename().string(), v.mse, v.mpjpe_mm, v.accel);
    }
    const bool improved = run.record(epoch, objective);
    const double seconds = run.seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.history.push_back({{"epoch", epoch + 1}, {"loss", s_loss / o.steps}, {"rot", s_rot / o.steps}, {"pos", s_pos / o.steps}, {"acc", s_acc / o.steps},
                       {"sigma_max", sigma_hi}, {"val_objective", objective}, {"validation", per_folder}});
    bar.log(fmt::format("epoch {:4d}  loss {:.5f}  | val{}{}", epoch + 1, s_loss / o.steps, line, improved ? " *" : ""));
    if (improved && dp.is_root()) {
      AgnosticModel m;
      m.net = net;
      m.tta = o.augment && N == 0;  // time reversal cannot stream
      m.sidecar = {{"kind", "mdn-denoiser"}, {"format_version", 2}, {"agnostic", true}, {"config", cfg.to_json()}, {"inference", {{"tta", m.tta}}}};
      m.sidecar["command"] = o.command_line;
      m.sidecar["training"] = {{"optimizer", o.optimizer}, {"lr", o.lr}, {"schedule", o.schedule}, {"batch", o.batch}, {"steps", o.steps},
                               {"epochs", o.epochs}, {"best_epoch", run.best_epoch}, {"seed", o.seed}, {"threads", o.threads}, {"noise", o.noise},
                               {"gaussian_share", o.gaussian_share}, {"mixture_jitter", o.mixture_jitter}, {"mixture_noises", o.mixture_noises},
                               {"sigma_draw", o.sigma_draw}, {"sigma_min", o.sigma_min}, {"sigma_max", o.sigma_max}, {"curriculum", o.curriculum},
                               {"augment", o.augment}, {"pos_loss", o.pos_loss}, {"weights", {{"pos", o.w_pos}, {"acc", o.w_acc}}}};
      if (init) m.sidecar["training"]["init"] = o.init;
      nlohmann::json data = nlohmann::json::array();
      for (const auto& s : sources)
        data.push_back({{"folder", s->folder}, {"joints", s->graph.size}, {"noise_space", noise_space_name(s->space)}, {"train_clips", s->data.paths_of_split(Split::Train)},
                        {"validation_clips", s->data.paths_of_split(Split::Validation)}});
      m.sidecar["data"] = data;
      m.sidecar["metrics"] = per_folder;
      m.sidecar["training_seconds"] = seconds;
      m.save(o.out);
    }
    std::string why;
    const bool stop = run.end_epoch(ckpt, epoch, seconds, rng, *net, opt, o.patience, o.stop_after, &why);
    if (!why.empty()) bar.log(why);
    if (stop) break;
  }
  bar.finish();
  return training_result(run, t0);
}

}  // namespace mdn
