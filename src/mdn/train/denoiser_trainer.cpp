#include "mdn/train/denoiser_trainer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

#include "mdn/data/mirror.hpp"
#include "mdn/data/pose_cache.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/nn/denoiser_model.hpp"
#include "mdn/nn/prior.hpp"
#include "mdn/nn/torch_threads.hpp"
#include "mdn/noise/noise_model.hpp"
#include "mdn/train/agnostic_trainer.hpp"
#include "mdn/train/graph_training.hpp"
#include "mdn/train/keypoint_trainer.hpp"
#include "mdn/train/checkpoint.hpp"
#include "mdn/train/data_parallel.hpp"
#include "mdn/train/training_windows.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/util/progress.hpp"

namespace mdn {

void apply_recipe(const std::string& recipe, DenoiserTrainOptions& o) {
  if (recipe.empty() || recipe == "default") return;
  if (recipe != "paper") throw InputError("--recipe", "expected paper or default, found '" + recipe + "'");
  o.optimizer = "sgd";
  o.lr = 0.1;
  o.momentum = 0.9;
  o.noise = "gaussian";
  o.w_acc = 0.0;
  o.w_amp = 0.01;
}

namespace {

struct Batch {
  torch::Tensor noisy, clean;
};

torch::Tensor second_difference(const torch::Tensor& p) {  // [B, T, ...] -> [B, T-2, ...]
  const int64_t T = p.size(1);
  return p.narrow(1, 2, T - 2) - 2 * p.narrow(1, 1, T - 2) + p.narrow(1, 0, T - 2);
}

struct Losses {
  torch::Tensor rot, pos, acc;
};

// pos: "mse" = mean squared coordinate error (m^2); "mpjpe" = mean joint distance (m), which
// weighs the small errors on clean frames as the MPJPE metric does.
Losses losses(const TorchFk& fk, const torch::Tensor& est, const torch::Tensor& clean, const torch::Tensor& clean_pos, const std::string& pos_loss) {
  Losses l;
  l.rot = (est - clean).pow(2).mean();
  const auto pe = fk.positions(est);
  l.pos = pos_loss == "mpjpe" ? ((pe - clean_pos).pow(2).sum(-1) + 1e-10).sqrt().mean() : (pe - clean_pos).pow(2).mean();
  l.acc = (second_difference(pe) - second_difference(clean_pos)).pow(2).mean();
  return l;
}

struct ValFigures {
  double mse = 0, mpjpe_mm = 0, accel = 0, objective = 0;
};

ValFigures validate(DenoiserNet& net, const TorchFk& fk, const torch::Tensor& noisy, const torch::Tensor& clean, const torch::Tensor& clean_pos,
                    const DenoiserTrainOptions& o) {
  torch::NoGradGuard ng;
  net->eval();
  ValFigures v;
  const auto est = net->forward(noisy).first;
  const auto l = losses(fk, est, clean, clean_pos, o.pos_loss);
  const auto pe = fk.positions(est);
  v.mse = l.rot.item<double>();
  v.mpjpe_mm = 1000 * (pe - clean_pos).norm(2, {-1}).mean().item<double>();
  v.accel = 1000 * (second_difference(pe) - second_difference(clean_pos)).norm(2, {-1}).mean().item<double>();
  v.objective = v.mse + o.w_pos * l.pos.item<double>() + o.w_acc * l.acc.item<double>();
  net->train();
  return v;
}

}  // namespace

DenoiserTrainResult train_denoiser(const DenoiserTrainOptions& o) {
  if (o.net.arch == "graph") return o.keypoints.empty() ? train_agnostic_denoiser(o) : train_keypoint_denoiser(o);
  if (!o.keypoints.empty()) throw InputError("--keypoints", "trains a graph model (--arch graph) on keypoints");
  if (o.stream) throw InputError("--stream", "trains a graph model for streams (--arch graph); a gru-stream model is one already");
  if (!o.init.empty()) throw InputError("--init", "fine-tunes a graph model (--arch graph) for now");
  const auto t0 = std::chrono::steady_clock::now();
  set_torch_threads(o.threads);
  torch::manual_seed(o.seed);
  std::mt19937_64 rng(o.seed * 7919 + 1);
  if (o.optimizer != "sgd" && o.optimizer != "adam") throw InputError("--optimizer", "expected sgd or adam, found '" + o.optimizer + "'");
  if (o.sigma_draw != "uniform" && o.sigma_draw != "log") throw InputError("--sigma-draw", "expected uniform or log, found '" + o.sigma_draw + "'");
  if (o.sigma_draw == "log" && !(o.sigma_min > 0)) throw InputError("--sigma-min", "must be positive with --sigma-draw log");
  if (!(o.gaussian_share >= 0 && o.gaussian_share <= 1)) throw InputError("--gaussian-share", "expected a fraction in [0, 1]");
  if (o.net.gate && (o.net.arch != "bigru" || !(o.net.base_sigma > 0)))
    throw InputError("--gate", "needs --arch bigru with a base (--base-sigma > 0)");
  if (o.pos_loss != "mse" && o.pos_loss != "mpjpe") throw InputError("--pos-loss", "expected mse or mpjpe, found '" + o.pos_loss + "'");
  NoiseDraw draw;
  draw.noise = o.noise;
  draw.sigma_draw = o.sigma_draw;
  draw.mixture_jitter = o.mixture_jitter;
  draw.sigma_min = o.sigma_min;
  draw.gaussian_share = o.gaussian_share;
  draw.others = mixture_kinds(o.mixture_noises);
  if (o.data.size() != 1) throw InputError("--data", "the " + o.net.arch + " denoiser trains on one folder (one skeleton); --arch graph takes several");
  const std::string& folder = o.data.front();
  if (o.mixture_jitter != "uniform" && o.mixture_jitter != "log" && o.mixture_jitter != "none")
    throw InputError("--mixture-jitter", "expected uniform, log or none, found '" + o.mixture_jitter + "'");
  if (o.mixture_jitter == "log" && !(o.sigma_min > 0)) throw InputError("--sigma-min", "must be positive with --mixture-jitter log");
  if (o.noise != "mixture" && o.noise != "gaussian") throw InputError("--noise", "expected mixture or gaussian, found '" + o.noise + "'");
  if (o.epochs < 1 || o.steps < 1 || o.batch < 1) throw InputError("--epochs/--steps/--batch", "must be positive");
  const DistributedOptions dist = resolve_distributed(o.distributed);
  const auto [first_window, end_window] = batch_slice(o.batch, dist);
  DataParallel dp(dist);
  const int local_batch = end_window - first_window;
  const bool quiet = o.quiet || !dp.is_root();

  Prior prior;
  bool have_prior = false;
  if (!o.prior.empty()) {
    prior = Prior::load(o.prior);
    have_prior = true;
  } else if (o.net.uses_prior_decoder()) {
    throw InputError("--prior", o.net.arch + " needs a prior (--prior PATH)");
  }
  DatasetOptions dopt;
  const std::vector<std::string> prior_joints = have_prior ? prior.body_joint_names() : std::vector<std::string>();
  const PoseCache data = PoseCache::open(folder, dopt, have_prior ? &prior_joints : nullptr, o.cache.empty() ? default_pose_cache_dir() : o.cache, quiet);
  if (have_prior) prior.match_clip(data.skeleton(), folder);
  const std::vector<int> validation = data.of_split(Split::Validation);
  if (validation.empty()) throw InputError(folder, "no clip falls in the validation split");
  PoseSpace space;
  space.skeleton = data.skeleton();
  space.body_joints = data.body_joints();
  space.fixed_rotations = have_prior ? prior.fixed_rotations : data.fixed_rotations();
  space.fps = data.fps();
  const TorchFk fk(space.skeleton, space.body_joints, space.fixed_rotations);

  DenoiserNetConfig cfg = o.net;
  cfg.input_dim = 3 * static_cast<int>(space.body_joints.size());
  cfg.sinusoid.fs = space.fps;
  if (have_prior) cfg.latent = prior.latent_dim();
  DenoiserNet net(cfg, have_prior ? prior.vae : Vae(nullptr));
  net->set_normalisation(to_tensor(data.train_mean()).squeeze(0), to_tensor(data.train_sd()).squeeze(0));

  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(net->network_parameters());
  const bool tune_decoder = cfg.arch == "bigru-prior" && o.decoder_lr > 0;
  if (tune_decoder) groups.emplace_back(net->decoder_parameters());
  std::unique_ptr<torch::optim::Optimizer> opt;
  if (o.optimizer == "sgd") {
    opt = std::make_unique<torch::optim::SGD>(groups, torch::optim::SGDOptions(o.lr).momentum(o.momentum).nesterov(true).weight_decay(o.weight_decay));
  } else {
    opt = std::make_unique<torch::optim::Adam>(groups, torch::optim::AdamOptions(o.lr).weight_decay(o.weight_decay));
  }
  auto set_lr = [&](double factor) {
    auto& pg = opt->param_groups();
    pg[0].options().set_lr(o.lr * factor);
    if (pg.size() > 1) pg[1].options().set_lr(o.decoder_lr * factor);
  };

  // The fixed validation set: the paper protocol's noise on validation windows.
  const Mirror mirror = find_mirror(space.skeleton, space.body_joints);
  const WindowSampler train_windows(data, cfg.window, o.augment ? &mirror : nullptr);
  torch::Tensor vnoisy, vclean, vpos;
  {
    std::vector<int> lengths;
    for (int c : validation) lengths.push_back(static_cast<int>(data.clips()[c].rows));
    const auto refs = draw_windows(lengths, cfg.window, 100, 12345);
    if (refs.empty()) throw InputError(folder, "no validation clip is as long as the window");
    vnoisy = torch::empty({static_cast<int64_t>(refs.size()), cfg.window, cfg.input_dim});
    vclean = torch::empty_like(vnoisy);
    for (size_t i = 0; i < refs.size(); ++i) {
      PoseMatrix w = data.read(validation[refs[i].clip], refs[i].start, cfg.window);
      make_axis_angle_continuous(w);
      vclean[i].copy_(to_tensor(w));
      std::mt19937_64 vr(777 + i);
      add_noise(w, space.fps, NoiseSpec{}, vr);
      vnoisy[i].copy_(to_tensor(w));
    }
    torch::NoGradGuard ng;
    vpos = fk.positions(vclean);
  }

  const std::string ckpt = !o.checkpoints.empty() ? o.checkpoints : std::filesystem::path(o.out).replace_extension(".ckpt").string();
  TrainingRun run;
  run.writes = dp.is_root();
  if (o.resume) run.resume(ckpt, *net, *opt, rng, quiet);
  dp.check_start(run.start_epoch, *net);

  Progress bar("train-denoiser", static_cast<long>(o.epochs) * o.steps, quiet);
  if (!quiet)
    bar.log(fmt::format("train-denoiser: {} ({} parameters), {} training clips, windows of {} frames, batch {}, {} steps/epoch, noise {}",
                        cfg.arch, [&] {
                          int64_t n = 0;
                          for (auto& p : net->network_parameters()) n += p.numel();
                          return n;
                        }(),
                        data.of_split(Split::Train).size(), cfg.window, o.batch, o.steps, o.noise) +
            (dp.size() > 1 ? fmt::format(", {} ranks of {} windows", dp.size(), local_batch) : ""));
  net->train();
  for (int epoch = run.start_epoch; epoch < o.epochs; ++epoch) {
    const double progress = static_cast<double>(epoch) / o.epochs;
    const double sigma_hi = o.curriculum > 0 ? o.sigma_start + (o.sigma_max - o.sigma_start) * std::min(1.0, progress / o.curriculum) : o.sigma_max;
    const double factor = o.schedule == "cosine" ? 0.02 + 0.98 * 0.5 * (1 + std::cos(M_PI * progress)) : 1.0;
    set_lr(factor);
    double s_loss = 0, s_rot = 0, s_pos = 0, s_acc = 0, s_amp = 0;
    for (int step = 0; step < o.steps; ++step) {
      auto noisy = torch::empty({local_batch, cfg.window, cfg.input_dim});
      auto clean = torch::empty_like(noisy);
      for (int b = 0; b < local_batch; ++b) {
        std::mt19937_64 wr = window_rng(o.seed, epoch, step, first_window + b);
        PoseMatrix w = train_windows.draw(wr);
        clean[b].copy_(to_tensor(w));
        corrupt_window(w, space.fps, draw, sigma_hi, wr);
        noisy[b].copy_(to_tensor(w));
      }
      torch::Tensor cpos;
      {
        torch::NoGradGuard ng;
        cpos = fk.positions(clean);
      }
      auto [est, amp] = net->forward(noisy);
      const Losses l = losses(fk, est, clean, cpos, o.pos_loss);
      auto loss = l.rot + o.w_pos * l.pos + o.w_acc * l.acc + o.w_amp * amp;
      opt->zero_grad();
      loss.backward();
      dp.average_gradients(net->parameters());
      torch::nn::utils::clip_grad_norm_(net->parameters(), 10.0);
      opt->step();
      s_loss += loss.item<double>();
      s_rot += l.rot.item<double>();
      s_pos += l.pos.item<double>();
      s_acc += l.acc.item<double>();
      s_amp += amp.item<double>();
      bar.update(static_cast<long>(epoch) * o.steps + step + 1,
                 fmt::format("epoch {} loss {:.4g} rot {:.3g} sigma<={:.2f}", epoch + 1, s_loss / (step + 1), s_rot / (step + 1), sigma_hi));
    }
    dp.average({&s_loss, &s_rot, &s_pos, &s_acc, &s_amp});  // the epoch means over every rank's windows
    dp.check_parameters(*net, epoch);
    const ValFigures v = validate(net, fk, vnoisy, vclean, vpos, o);
    const bool improved = run.record(epoch, v.objective);
    const double seconds = run.seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.history.push_back({{"epoch", epoch + 1}, {"loss", s_loss / o.steps}, {"rot", s_rot / o.steps}, {"pos", s_pos / o.steps}, {"acc", s_acc / o.steps},
                       {"amp", s_amp / o.steps}, {"sigma_max", sigma_hi}, {"val_mse", v.mse}, {"val_mpjpe_mm", v.mpjpe_mm}, {"val_accel", v.accel},
                       {"val_objective", v.objective}});
    bar.log(fmt::format("epoch {:4d}  loss {:.5f}  rot {:.5f}  | val mse {:.5f} mpjpe {:.1f} mm accel {:.2f}{}  sigma<={:.2f}", epoch + 1,
                        s_loss / o.steps, s_rot / o.steps, v.mse, v.mpjpe_mm, v.accel, improved ? " *" : "", sigma_hi));
    if (improved && dp.is_root()) {
      DenoiserModel m;
      static_cast<PoseSpace&>(m) = space;
      m.members = {net};
      m.sidecar = nlohmann::json::object();
      m.sidecar["kind"] = "mdn-denoiser";
      m.sidecar["format_version"] = 1;
      space.write_json(m.sidecar);
      m.sidecar["config"] = cfg.to_json();
      if (have_prior) {
        m.sidecar["prior_config"] = prior.vae->config().to_json();
        m.sidecar["prior"] = o.prior;
      }
      m.sidecar["command"] = o.command_line;
      m.sidecar["training"] = {{"optimizer", o.optimizer}, {"lr", o.lr}, {"momentum", o.momentum}, {"decoder_lr", o.decoder_lr},
                               {"schedule", o.schedule}, {"batch", o.batch}, {"steps", o.steps}, {"epochs", o.epochs}, {"best_epoch", run.best_epoch},
                               {"seed", o.seed}, {"threads", o.threads}, {"noise", o.noise}, {"gaussian_share", o.gaussian_share}, {"mixture_jitter", o.mixture_jitter}, {"mixture_noises", o.mixture_noises}, {"sigma_draw", o.sigma_draw}, {"sigma_min", o.sigma_min}, {"sigma_max", o.sigma_max},
                               {"curriculum", o.curriculum}, {"augment", o.augment}, {"pos_loss", o.pos_loss}, {"weights", {{"pos", o.w_pos}, {"acc", o.w_acc}, {"amp", o.w_amp}}}};
      m.sidecar["data"] = {{"folder", folder}, {"fps", data.fps()}, {"train_clips", data.paths_of_split(Split::Train)},
                           {"validation_clips", data.paths_of_split(Split::Validation)}};
      m.sidecar["metrics"] = {{"validation_mse", v.mse}, {"validation_mpjpe_mm", v.mpjpe_mm}, {"validation_accel", v.accel}};
      m.sidecar["training_seconds"] = seconds;
      m.save(o.out);
    }
    std::string why;
    const bool stop = run.end_epoch(ckpt, epoch, seconds, rng, *net, *opt, o.patience, o.stop_after, &why);
    if (!why.empty()) bar.log(why);
    if (stop) break;
  }
  bar.finish();
  return training_result(run, t0);
}

}  // namespace mdn
