#include "mdn/train/prior_trainer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "mdn/data/mirror.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/nn/prior.hpp"
#include "mdn/nn/torch_threads.hpp"
#include "mdn/train/checkpoint.hpp"
#include "mdn/train/data_parallel.hpp"
#include "mdn/train/training_windows.hpp"
#include "mdn/train/linear_init.hpp"
#include "mdn/train/prior_data.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/util/progress.hpp"

namespace mdn {

namespace {

// Mean and coefficient of variation of latent distances between successive frames.
std::pair<double, double> successive_latent_distance(Vae& vae, const std::vector<torch::Tensor>& clips) {
  torch::NoGradGuard ng;
  double sum = 0, sum2 = 0;
  long n = 0;
  for (const auto& c : clips) {
    if (c.size(0) < 2) continue;
    const auto mu = vae->encode(c).first;
    const auto d = (mu.narrow(0, 1, c.size(0) - 1) - mu.narrow(0, 0, c.size(0) - 1)).norm(2, {1}).to(torch::kFloat64);
    sum += d.sum().item<double>();
    sum2 += (d * d).sum().item<double>();
    n += d.size(0);
  }
  const double mean = n ? sum / n : 0.0;
  const double var = n ? std::max(0.0, sum2 / n - mean * mean) : 0.0;
  return {mean, mean > 0 ? std::sqrt(var) / mean : 0.0};
}

struct ValMetrics {
  double mse = 0, mpjpe_mm = 0, pos_mse = 0;
};

ValMetrics validate(Vae& vae, const TorchFk& fk, const torch::Tensor& x, const torch::Tensor& pos) {
  torch::NoGradGuard ng;
  vae->eval();
  ValMetrics m;
  const int64_t N = x.size(0), B = 8192;
  double se = 0, pe = 0, pse = 0;
  for (int64_t s = 0; s < N; s += B) {
    const int64_t n = std::min(B, N - s);
    const auto xb = x.narrow(0, s, n);
    const auto rec = vae->decode(vae->encode(xb).first);
    se += (rec - xb).pow(2).sum().item<double>();
    const auto d = fk.positions(rec) - pos.narrow(0, s, n);
    pe += d.norm(2, {-1}).sum().item<double>();
    pse += d.pow(2).sum().item<double>();
  }
  m.mse = se / (N * x.size(1));
  m.mpjpe_mm = 1000.0 * pe / (N * pos.size(1));
  m.pos_mse = pse / (N * pos.size(1) * 3);
  vae->train();
  return m;
}

double lr_at(const PriorTrainOptions& o, int epoch, double plateau_factor) {
  if (o.schedule == "cosine") return o.lr * (0.01 + 0.99 * 0.5 * (1 + std::cos(M_PI * epoch / std::max(1, o.epochs))));
  if (o.schedule == "plateau") return o.lr * plateau_factor;
  return o.lr;
}

void set_lr(torch::optim::Optimizer& opt, double lr) {
  for (auto& g : opt.param_groups()) g.options().set_lr(lr);
}

}  // namespace

PriorTrainResult train_prior(const PriorTrainOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  set_torch_threads(o.threads);
  torch::manual_seed(o.seed);
  if (o.optimizer != "sgd" && o.optimizer != "adam") throw InputError("--optimizer", "expected sgd or adam, found '" + o.optimizer + "'");
  if (o.schedule != "cosine" && o.schedule != "constant" && o.schedule != "plateau")
    throw InputError("--schedule", "expected cosine, constant or plateau, found '" + o.schedule + "'");
  if (o.epochs < 1 || o.batch < 1) throw InputError("--epochs/--batch", "must be positive");
  DataParallel dp(resolve_distributed(o.distributed));
  const bool quiet = o.quiet || !dp.is_root();

  DatasetOptions dopt;
  PriorData data = PriorData::load(o.data, dopt, quiet);
  if (data.validation.empty()) throw InputError(o.data, "no clip falls in the validation split");
  const Mirror mirror = find_mirror(data.skeleton, data.body_joints);
  std::vector<PoseMatrix> train_clips = data.train;
  if (o.mirror && mirror.valid)
    for (const auto& c : data.train) train_clips.push_back(mirror_pose(c, mirror));
  const PoseMatrix train_all = stack_rows(train_clips);
  const PoseMatrix val_all = stack_rows(data.validation);

  VaeConfig cfg = o.vae;
  cfg.input_dim = static_cast<int>(train_all.cols());
  Prior prior;
  prior.vae = Vae(cfg);
  prior.skeleton = data.skeleton;
  prior.body_joints = data.body_joints;
  prior.fixed_rotations = data.fixed_rotations;
  prior.fps = data.fps;
  prior.fk = TorchFk(data.skeleton, data.body_joints, data.fixed_rotations);
  Vae& vae = prior.vae;

  const Eigen::MatrixXd metric = o.position_metric > 0 ? position_metric(prior.fk, train_all, 256, o.seed) : Eigen::MatrixXd();
  const LinearAutoencoder lin = fit_linear_autoencoder(train_all, cfg.latent, metric, o.position_metric);
  const double scale = std::sqrt((train_all.rowwise() - lin.mean.transpose()).array().square().mean());
  vae->initialise(to_tensor(lin.mean.transpose()).squeeze(0), scale, to_tensor(lin.encoder), to_tensor(lin.decoder));

  const auto X = to_tensor(train_all);
  const auto Xv = to_tensor(val_all);
  torch::Tensor P, Pv;
  {
    torch::NoGradGuard ng;
    P = prior.fk.positions(X);
    Pv = prior.fk.positions(Xv);
  }
  std::vector<torch::Tensor> seq;
  for (const auto& c : data.train) seq.push_back(to_tensor(c));

  std::unique_ptr<torch::optim::Optimizer> opt;
  if (o.optimizer == "sgd")
    opt = std::make_unique<torch::optim::SGD>(vae->parameters(), torch::optim::SGDOptions(o.lr).momentum(o.momentum).nesterov(true).weight_decay(o.weight_decay));
  else
    opt = std::make_unique<torch::optim::Adam>(vae->parameters(), torch::optim::AdamOptions(o.lr).weight_decay(o.weight_decay));

  const std::string ckpt = !o.checkpoints.empty() ? o.checkpoints : std::filesystem::path(o.out).replace_extension(".ckpt").string();
  PriorTrainResult res;
  int start_epoch = 0;
  double best = 1e300, plateau = 1.0;
  int best_epoch = 0, since_best = 0;
  nlohmann::json history = nlohmann::json::array();
  double seconds_before = 0;  // training time of earlier runs that this one resumes
  if (o.resume) {
    std::vector<std::string> warnings;
    auto rec = load_latest_checkpoint(ckpt, *vae, *opt, &warnings);
    for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
    if (rec) {
      start_epoch = rec->epoch;
      best = rec->state.at("best").get<double>();
      best_epoch = rec->state.at("best_epoch").get<int>();
      since_best = rec->state.at("since_best").get<int>();
      plateau = rec->state.at("plateau").get<double>();
      history = rec->state.at("history");
      seconds_before = rec->state.value("seconds", 0.0);
      if (!quiet) fmt::print(stderr, "resuming after epoch {} from {}\n", start_epoch, ckpt);
    } else if (!quiet) {
      fmt::print(stderr, "no checkpoint in {}; starting afresh\n", ckpt);
    }
  }

  dp.check_start(start_epoch, *vae);
  const int64_t N = X.size(0);
  const int64_t steps = (N + o.batch - 1) / o.batch;
  Progress bar("train-prior", static_cast<long>(o.epochs) * steps, quiet);
  if (!quiet)
    bar.log(fmt::format("train-prior: {} training poses ({} clips{}), {} validation poses, D={}, latent={}, {} steps/epoch",
                        N, data.train.size(), o.mirror && mirror.valid ? ", mirrored" : "", Xv.size(0), cfg.input_dim, cfg.latent, steps) +
            (dp.size() > 1 ? fmt::format(", {} ranks", dp.size()) : ""));
  vae->train();
  int epochs_this_run = 0;
  double alpha = 0, alpha_cv = 0;
  for (int epoch = start_epoch; epoch < o.epochs; ++epoch) {
    std::tie(alpha, alpha_cv) = successive_latent_distance(vae, seq);
    vae->train();
    set_lr(*opt, lr_at(o, epoch, plateau));
    // The generators are the epoch's and the step's, not the process's: every rank draws the same
    // permutation and, for each sample of a step, the noise one process would draw for it.
    const auto perm = torch::randperm(N, torch_generator(o.seed, epoch, -1), torch::kLong);
    double s_loss = 0, s_kl = 0, s_rot = 0, s_pos = 0, s_grad = 0;
    for (int64_t b = 0; b < steps; ++b) {
      const int64_t nb = std::min<int64_t>(o.batch, N - b * o.batch);
      const int64_t lo = nb * dp.rank() / dp.size(), hi = nb * (dp.rank() + 1) / dp.size();
      opt->zero_grad();
      if (lo == hi) {  // a last batch smaller than the world: this rank has no sample of it
        dp.average_gradients(vae->parameters());
        opt->step();
        continue;
      }
      auto gen = torch_generator(o.seed, epoch, static_cast<int>(b));
      const auto eps_in = o.input_noise > 0 ? torch::randn({nb, X.size(1)}, gen).narrow(0, lo, hi - lo) : torch::Tensor();
      const auto eps_z = torch::randn({nb, cfg.latent}, gen).narrow(0, lo, hi - lo);
      const auto eps_d = torch::randn({nb, cfg.latent}, gen).narrow(0, lo, hi - lo);
      const auto idx = perm.narrow(0, b * o.batch + lo, hi - lo);
      const auto x = X.index_select(0, idx);
      const auto p = P.index_select(0, idx);
      auto xin = o.input_noise > 0 ? x + o.input_noise * eps_in : x;
      auto [mu, logvar] = vae->encode(xin);
      const auto z = mu + torch::exp(0.5 * logvar) * eps_z;
      const auto rec = vae->decode(z);
      const auto l_rot = (rec - x).pow(2).mean();
      const auto l_pos = (prior.fk.positions(rec) - p).pow(2).mean();
      const auto l_kl = (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp()).sum(-1)).mean();
      auto loss = o.w_rot * l_rot + o.w_pos * l_pos + o.w_kl * l_kl;
      torch::Tensor l_grad = torch::zeros({});
      if (o.w_grad > 0 && alpha > 0) {
        auto d = eps_d / eps_d.norm(2, {-1}, true);
        const auto center = vae->decode(mu);
        const auto dp = (center - vae->decode(mu + alpha * d)).norm(2, {-1});
        const auto dm = (center - vae->decode(mu - alpha * d)).norm(2, {-1});
        l_grad = (dp - dm).pow(2).mean();
        loss = loss + o.w_grad * l_grad;
      }
      const double share = static_cast<double>((hi - lo) * dp.size()) / nb;  // the ranks' average gradient is the whole batch's
      (loss * share).backward();
      dp.average_gradients(vae->parameters());
      opt->step();
      s_loss += loss.item<double>() * share;
      s_kl += l_kl.item<double>() * share;
      s_rot += l_rot.item<double>() * share;
      s_pos += l_pos.item<double>() * share;
      s_grad += l_grad.item<double>() * share;
      bar.update(static_cast<long>(epoch) * steps + b + 1,
                 fmt::format("epoch {} loss {:.4g} rot {:.3g} pos {:.3g} kl {:.3g} grad {:.3g}", epoch + 1, s_loss / (b + 1), s_rot / (b + 1),
                             s_pos / (b + 1), s_kl / (b + 1), s_grad / (b + 1)));
    }
    dp.average({&s_loss, &s_kl, &s_rot, &s_pos, &s_grad});  // the epoch means over every rank's windows
    dp.check_parameters(*vae, epoch);
    const ValMetrics v = validate(vae, prior.fk, Xv, Pv);
    const double objective = o.w_rot * v.mse + o.w_pos * v.pos_mse;
    const bool improved = objective < best;
    if (improved) {
      best = objective;
      best_epoch = epoch + 1;
      since_best = 0;
    } else {
      ++since_best;
      if (o.schedule == "plateau" && since_best % 10 == 0) plateau *= 0.5;
    }
    nlohmann::json h = {{"epoch", epoch + 1},     {"loss", s_loss / steps}, {"rot", s_rot / steps},   {"pos", s_pos / steps},
                        {"kl", s_kl / steps},     {"grad", s_grad / steps}, {"val_mse", v.mse},      {"val_mpjpe_mm", v.mpjpe_mm}, {"val_objective", objective},
                        {"alpha", alpha},         {"alpha_cv", alpha_cv},   {"lr", lr_at(o, epoch, plateau)}};
    history.push_back(h);
    bar.log(fmt::format("epoch {:4d}  loss {:.5f}  rot {:.5f}  pos {:.6f}  kl {:.2f}  grad {:.2e}  | val mse {:.5f} mpjpe {:.1f} mm{}  alpha {:.3f}",
                        epoch + 1, s_loss / steps, s_rot / steps, s_pos / steps, s_kl / steps, s_grad / steps, v.mse, v.mpjpe_mm,
                        improved ? " *" : "", alpha));
    if (improved && dp.is_root()) {
      prior.alpha = alpha;
      prior.sidecar = nlohmann::json::object();
      prior.describe_into_sidecar();
      prior.sidecar["alpha_cv"] = alpha_cv;
      prior.sidecar["command"] = o.command_line;
      prior.sidecar["training"] = {{"optimizer", o.optimizer}, {"lr", o.lr}, {"momentum", o.momentum}, {"weight_decay", o.weight_decay},
                                   {"schedule", o.schedule}, {"batch", o.batch}, {"epochs", o.epochs}, {"best_epoch", best_epoch},
                                   {"seed", o.seed}, {"threads", o.threads}, {"mirror", o.mirror && mirror.valid}, {"input_noise", o.input_noise},
                                   {"position_metric", o.position_metric},
                                   {"weights", {{"kl", o.w_kl}, {"rot", o.w_rot}, {"pos", o.w_pos}, {"grad", o.w_grad}}}};
      prior.sidecar["data"] = {{"folder", o.data}, {"fps", data.fps}, {"train_clips", data.train_clips}, {"validation_clips", data.validation_clips},
                               {"test_clips", data.test_clips}, {"train_poses", N}};
      prior.sidecar["normalisation"] = {{"mean", std::vector<double>(lin.mean.data(), lin.mean.data() + lin.mean.size())}, {"scale", scale}};
      prior.sidecar["metrics"] = {{"validation_mse", v.mse}, {"validation_mpjpe_mm", v.mpjpe_mm}};
      prior.sidecar["training_seconds"] = seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      prior.save(o.out);
    }
    CheckpointRecord rec;
    rec.epoch = epoch + 1;
    const double seconds = seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rec.state = {{"best", best}, {"best_epoch", best_epoch}, {"since_best", since_best}, {"plateau", plateau}, {"history", history},
                 {"seconds", seconds}};
    // history.json first: the checkpoint's seal is the last act of an epoch, so a sealed epoch is
    // always in history.json (after a kill, it may list one epoch more; --resume rewrites it).
    if (dp.is_root()) {
      std::filesystem::create_directories(ckpt);
      write_json_file((std::filesystem::path(ckpt) / "history.json").string(), history);
      save_checkpoint(ckpt, rec, *vae, *opt);
    }
    ++epochs_this_run;
    if (o.patience > 0 && since_best >= o.patience) {
      bar.log(fmt::format("no improvement for {} epochs: stopping (best epoch {})", o.patience, best_epoch));
      break;
    }
    if (o.stop_after > 0 && epochs_this_run >= o.stop_after) break;
  }
  bar.finish();
  res.epochs_run = epochs_this_run;
  res.best_epoch = best_epoch;
  res.best_val_objective = best;
  res.history = history;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace mdn
