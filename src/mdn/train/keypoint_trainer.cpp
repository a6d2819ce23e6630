#include "mdn/train/keypoint_trainer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/core/missing_points.hpp"
#include "mdn/eval/camera_projection.hpp"
#include "mdn/eval/evaluation.hpp"
#include "mdn/eval/keypoints_from_motion.hpp"
#include "mdn/feet/foot_rig.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/nn/agnostic_model.hpp"
#include "mdn/nn/keypoint_windows.hpp"
#include "mdn/nn/torch_threads.hpp"
#include "mdn/noise/keypoint_noise.hpp"
#include "mdn/train/checkpoint.hpp"
#include "mdn/train/graph_training.hpp"
#include "mdn/train/training_windows.hpp"
#include "mdn/util/progress.hpp"

namespace mdn {

namespace {

constexpr double kValidationNoiseScale = 1.5;

struct KeypointSource {
  std::string folder;
  std::vector<Keypoints> train;
  std::vector<Keypoints> joints;  // the same clips as the skeleton's own joints (a layout of its tree)
  std::vector<UpAxis> up;
  std::vector<double> lengths;
  long frames = 0;
  std::vector<Track> vclean, vnoisy;
};

// The positions of a keypoint track as frames x (points dims), missing points filled.
Track track_of(const Keypoints& k) {
  std::vector<double> filled;
  fill_missing_points(k.data(), filled, k.num_frames(), k.num_points(), k.dims());
  const Eigen::Index C = static_cast<Eigen::Index>(k.num_points()) * k.dims();
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(filled.data(), k.num_frames(), C);
}

KeypointNoiseSpec scaled_estimator(double scale, double rates) { return scaled_keypoint_noise(keypoint_noise_preset("estimator"), scale, rates); }

// The skeleton's joints as a keypoint layout, in mm: every joint but those at their parent's
// place (zero offsets: the same point twice), each joint's bone from its nearest kept ancestor.
Keypoints skeleton_keypoints(const Motion& m) {
  const Skeleton& sk = m.skeleton();
  const int J = sk.num_joints();
  std::vector<int> slot(J, -1), kept;
  std::vector<std::string> names;
  for (int j = 0; j < J; ++j)
    if (sk.parent(j) < 0 || sk.joint(j).offset.norm() > 1e-6) {
      slot[j] = static_cast<int>(kept.size());
      kept.push_back(j);
      names.push_back(sk.joint(j).name);
    }
  std::vector<std::pair<int, int>> bones;
  for (int j : kept) {
    int a = sk.parent(j);
    while (a >= 0 && slot[a] < 0) a = sk.parent(a);
    if (a >= 0) bones.push_back({slot[a], slot[j]});
  }
  const double unit = sk.unit_mm() > 0 ? sk.unit_mm() : 1.0;
  Keypoints k(std::make_shared<const KeypointLayout>("skeleton", names, 3, bones), m.fps(), m.num_frames());
  const Eigen::MatrixX3d p = joint_positions(m);
  for (int f = 0; f < m.num_frames(); ++f)
    for (size_t i = 0; i < kept.size(); ++i)
      for (int c = 0; c < 3; ++c) k.point(f, static_cast<int>(i))[c] = unit * p(static_cast<Eigen::Index>(f) * J + kept[i], c);
  return k;
}

// A random layout of a skeleton's joints: each point kept with probability `keep` (at least 8),
// each kept point's bone from its nearest kept ancestor; `points` receives the kept indices.
std::shared_ptr<const KeypointLayout> random_sublayout(const KeypointLayout& full, std::mt19937_64& rng, std::vector<int>& points) {
  std::uniform_real_distribution<double> u(0, 1);
  const int P = full.num_points();
  std::vector<int> parent(P, -1);
  for (const auto& [a, b] : full.bones()) parent[b] = a;
  const double keep = 0.4 + 0.6 * u(rng);
  std::vector<int> slot(P, -1);
  for (int tries = 0; tries < 20; ++tries) {
    points.clear();
    for (int k = 0; k < P; ++k)
      if (u(rng) < keep) points.push_back(k);
    if (static_cast<int>(points.size()) >= std::min(8, P)) break;
  }
  if (static_cast<int>(points.size()) < std::min(8, P)) {
    points.resize(P);
    for (int k = 0; k < P; ++k) points[k] = k;
  }
  std::vector<std::string> names;
  for (size_t i = 0; i < points.size(); ++i) {
    slot[points[i]] = static_cast<int>(i);
    names.push_back(full.point_names()[points[i]]);
  }
  std::vector<std::pair<int, int>> bones;
  for (int k : points) {
    int a = parent[k];
    while (a >= 0 && slot[a] < 0) a = parent[a];
    if (a >= 0) bones.push_back({slot[a], slot[k]});
  }
  return std::make_shared<const KeypointLayout>("skeleton", names, 3, bones);
}

Keypoints select_points(const Keypoints& k, const std::shared_ptr<const KeypointLayout>& layout, const std::vector<int>& points) {
  Keypoints out(layout, k.fps(), k.num_frames());
  for (int f = 0; f < k.num_frames(); ++f)
    for (size_t i = 0; i < points.size(); ++i) std::copy(k.point(f, points[i]), k.point(f, points[i]) + 3, out.point(f, static_cast<int>(i)));
  return out;
}

std::unique_ptr<KeypointSource> load_source(const std::string& folder, const std::string& layout, int T, bool quiet) {
  auto s = std::make_unique<KeypointSource>();
  s->folder = folder;
  const SplitClips clips = load_split_clips(folder, true, quiet);
  for (const auto& c : clips.train) {
    if (c.motion.num_frames() < 2) continue;
    s->train.push_back(keypoints_from_motion(c.motion, layout, c.ref.path));
    s->joints.push_back(skeleton_keypoints(c.motion));
    s->up.push_back(find_up_axis(c.motion, find_foot_rig(c.motion.skeleton(), {}, c.ref.path)));
    s->lengths.push_back(c.motion.num_frames());
    s->frames += c.motion.num_frames();
  }
  if (s->train.empty()) throw InputError(folder, "no training clip of two frames or more");
  std::vector<Keypoints> val;
  std::vector<int> lengths;
  for (const auto& c : clips.validation) {
    val.push_back(keypoints_from_motion(c.motion, layout, c.ref.path));
    lengths.push_back(c.motion.num_frames());
  }
  const auto refs = draw_windows(lengths, T, 100, 12345);
  if (refs.empty()) throw InputError(folder, "no validation clip is as long as the window");
  const KeypointNoiseSpec noise = scaled_estimator(kValidationNoiseScale, 1.0);
  for (size_t i = 0; i < refs.size(); ++i) {
    const Keypoints clean = val[refs[i].clip].slice(refs[i].start, refs[i].start + T);
    s->vclean.push_back(track_of(clean));
    s->vnoisy.push_back(track_of(noisy_keypoints(clean, noise, 1.0, 777 + i)));
  }
  return s;
}

// A training window: T frames from `start` at `speed` source frames per frame (linear interpolation).
Keypoints resampled_window(const Keypoints& k, double start, double speed, int T) {
  Keypoints w(k.shared_layout(), k.fps(), T);
  const int P = k.num_points(), D = k.dims();
  for (int i = 0; i < T; ++i) {
    const double t = start + i * speed;
    const int a = std::min(static_cast<int>(t), k.num_frames() - 1), b = std::min(a + 1, k.num_frames() - 1);
    const double u = t - a;
    for (int p = 0; p < P; ++p)
      for (int c = 0; c < D; ++c) w.point(i, p)[c] = (1 - u) * k.point(a, p)[c] + u * k.point(b, p)[c];
  }
  return w;
}

torch::Tensor second_difference(const torch::Tensor& p) {  // [B, T, ...] -> [B, T-2, ...]
  const int64_t T = p.size(1);
  return p.narrow(1, 2, T - 2) - 2 * p.narrow(1, 1, T - 2) + p.narrow(1, 0, T - 2);
}

struct ValFigures {
  double mpjpe_mm = 0, accel = 0, noisy_mpjpe_mm = 0, bone_std = 0, noisy_bone_std = 0;
};

// The mean over bones of each bone length's standard deviation over the window.
double bone_std(const Track& w, const KeypointLayout& layout) {
  const int D = 3;
  double sum = 0;
  for (const auto& [a, b] : layout.bones()) {
    double m = 0, m2 = 0;
    for (Eigen::Index t = 0; t < w.rows(); ++t) {
      const double l = (w.block(t, a * D, 1, D) - w.block(t, b * D, 1, D)).norm();
      m += l / w.rows();
      m2 += l * l / w.rows();
    }
    sum += std::sqrt(std::max(0.0, m2 - m * m));
  }
  return layout.bones().empty() ? 0.0 : sum / layout.bones().size();
}

ValFigures validate(AgnosticNet& net, const KeypointSource& s, const JointGraph& graph, const KeypointLayout& layout) {
  const int D = 3;
  torch::NoGradGuard ng;
  net->eval();
  const KeypointFrames c = canonical_keypoints(s.vnoisy, D, graph);
  const std::vector<Track> est = keypoints_from_canonical(c, net->forward(c.windows, graph));
  net->train();
  ValFigures v;
  const int P = graph.size;
  double n = 0;
  for (size_t i = 0; i < est.size(); ++i) {
    const Track& e = est[i];
    const Track& g = s.vclean[i];
    for (Eigen::Index t = 0; t < e.rows(); ++t)
      for (int p = 0; p < P; ++p) {
        v.mpjpe_mm += (e.block(t, p * D, 1, D) - g.block(t, p * D, 1, D)).norm();
        v.noisy_mpjpe_mm += (s.vnoisy[i].block(t, p * D, 1, D) - g.block(t, p * D, 1, D)).norm();
        n += 1;
      }
    v.bone_std += bone_std(e, layout) / est.size();
    v.noisy_bone_std += bone_std(s.vnoisy[i], layout) / est.size();
    for (Eigen::Index t = 1; t + 1 < e.rows(); ++t) {
      const Track ae = e.row(t + 1) - 2 * e.row(t) + e.row(t - 1), ag = g.row(t + 1) - 2 * g.row(t) + g.row(t - 1);
      for (int p = 0; p < P; ++p) v.accel += (ae.middleCols(p * D, D) - ag.middleCols(p * D, D)).norm() / (P * (e.rows() - 2.0) * est.size());
    }
  }
  v.mpjpe_mm /= n;
  v.noisy_mpjpe_mm /= n;
  return v;
}

}  // namespace

DenoiserTrainResult train_keypoint_denoiser(const DenoiserTrainOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  set_torch_threads(o.threads);
  torch::manual_seed(o.seed);
  std::mt19937_64 rng(o.seed * 7919 + 1);
  if (o.data.empty()) throw InputError("--data", "name at least one folder");
  if (o.stream) throw InputError("--stream", "a keypoint model is trained offline (no --stream with --keypoints)");
  if (o.optimizer != "adam") throw InputError("--optimizer", "the graph denoiser trains with adam");
  if (o.epochs < 1 || o.steps < 1 || o.batch < 1) throw InputError("--epochs/--steps/--batch", "must be positive");
  if (!(o.two_d_share >= 0 && o.two_d_share <= 1)) throw InputError("--two-d-share", "must be in [0, 1]");
  if (!(o.layout_share >= 0 && o.layout_share <= 1)) throw InputError("--layout-share", "must be in [0, 1]");
  if (resolve_distributed(o.distributed).world_size > 1) throw InputError("--world-size", "keypoint training runs in one process");
  const auto layout3 = named_layout(o.keypoints, 3), layout2 = named_layout(o.keypoints, 2);
  if (!layout3) throw InputError("--keypoints", "unknown layout '" + o.keypoints + "'");
  const JointGraph graph = JointGraph::of(*layout3);
  const bool quiet = o.quiet;

  std::optional<AgnosticModel> init;
  AgnosticNetConfig cfg = graph_net_config(o, true, init);
  const int T = cfg.window;
  std::vector<std::unique_ptr<KeypointSource>> sources;
  for (const auto& f : o.data) sources.push_back(load_source(f, o.keypoints, T, quiet));
  std::vector<double> pick_weights;
  for (const auto& s : sources) pick_weights.push_back(std::sqrt(static_cast<double>(s->frames)));

  AgnosticNet net(cfg);
  if (init) copy_weights(init->net, net);
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(o.lr).weight_decay(o.weight_decay));
  const std::string ckpt = !o.checkpoints.empty() ? o.checkpoints : std::filesystem::path(o.out).replace_extension(".ckpt").string();
  TrainingRun run;
  if (o.resume) run.resume(ckpt, *net, opt, rng, quiet);

  Progress bar("train-denoiser", static_cast<long>(o.epochs) * o.steps, quiet);
  if (!quiet) {
    int64_t n = 0;
    for (auto& p : net->parameters()) n += p.numel();
    std::string what;
    for (const auto& s : sources)
      what += fmt::format("{}{}: {} training clips, {} frames", what.empty() ? "" : "; ", s->folder, s->train.size(), s->frames);
    bar.log(fmt::format("train-denoiser: graph over keypoints ({}, {} points; {} parameters{}), windows of {} frames, batch {}, {} steps/epoch; {}",
                        o.keypoints, graph.size, n, init ? ", from " + o.init : "", T, o.batch, o.steps, what));
  }
  net->train();
  std::uniform_real_distribution<double> u(0, 1);
  const PinholeCamera camera;
  for (int epoch = run.start_epoch; epoch < o.epochs; ++epoch) {
    const double progress = static_cast<double>(epoch) / o.epochs;
    const double factor = o.schedule == "cosine" ? 0.02 + 0.98 * 0.5 * (1 + std::cos(M_PI * progress)) : 1.0;
    opt.param_groups()[0].options().set_lr(o.lr * factor);
    double s_loss = 0, s_pos = 0, s_acc = 0;
    for (int step = 0; step < o.steps; ++step) {
      std::mt19937_64 step_rng = window_rng(o.seed, epoch, step, -1);
      const KeypointSource& s = *sources[std::discrete_distribution<int>(pick_weights.begin(), pick_weights.end())(step_rng)];
      const bool two_d = u(step_rng) < o.two_d_share;
      const int D = two_d ? 2 : 3;
      // A share of the steps on a random layout of the skeleton's own joints, so that the network
      // learns no one layout's tree (the layout it is named for, and any other).
      std::vector<int> points;
      std::shared_ptr<const KeypointLayout> sub;
      if (o.augment && u(step_rng) < o.layout_share) sub = random_sublayout(s.joints.front().layout(), step_rng, points);
      const JointGraph step_graph = sub ? JointGraph::of(*sub) : graph;
      std::vector<Track> clean, noisy;
      std::discrete_distribution<int> pick_clip(s.lengths.begin(), s.lengths.end());
      for (int b = 0; b < o.batch; ++b) {
        std::mt19937_64 wr = window_rng(o.seed, epoch, step, b);
        const int ci = pick_clip(wr);
        const Keypoints& track = sub ? s.joints[ci] : s.train[ci];
        double speed = o.augment ? std::exp(std::log(0.5) + u(wr) * std::log(4.0)) : 1.0;
        speed = std::min(speed, (track.num_frames() - 1.0) / (T - 1.0));
        const double span = (T - 1) * speed, start = u(wr) * std::max(0.0, track.num_frames() - 1 - span);
        Keypoints w = resampled_window(track, start, speed, T);
        if (o.augment && u(wr) < 0.5) w = resampled_window(w, T - 1, -1.0, T);
        if (sub) w = select_points(w, sub, points);
        double unit = 1.0;
        if (two_d) {
          PinholeCamera cam = camera;
          cam.azimuth_rad = u(wr) * 2 * M_PI;
          w = project_to_camera(w, s.up[ci], cam);
          unit = 1.0 / cam.pixels_per_mm();
        }
        KeypointNoiseSpec noise;
        if (u(wr) < 0.2) {
          noise.sigma = std::exp(std::log(2.0) + u(wr) * std::log(40.0));
        } else {
          const double scale = std::exp(std::log(0.25) + u(wr) * std::log(10.0));
          noise = scaled_estimator(scale, 2 * u(wr));
        }
        clean.push_back(track_of(w));
        noisy.push_back(track_of(noisy_keypoints(w, noise, unit, wr())));
      }
      const KeypointFrames c = canonical_keypoints(noisy, D, step_graph);
      torch::Tensor zc;
      {
        torch::NoGradGuard ng;
        zc = canonical_coordinates(c, clean);
      }
      const auto zh = net->forward(c.windows, step_graph);
      const auto pos = ((zh - zc).pow(2).sum(-1) + 1e-10).sqrt().mean();
      const auto acc = (second_difference(zh) - second_difference(zc)).pow(2).sum(-1).mean();
      auto loss = pos + o.w_acc * acc;
      opt.zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(net->parameters(), 10.0);
      opt.step();
      s_loss += loss.item<double>();
      s_pos += pos.item<double>();
      s_acc += acc.item<double>();
      bar.update(static_cast<long>(epoch) * o.steps + step + 1, fmt::format("epoch {} loss {:.4g}", epoch + 1, s_loss / (step + 1)));
    }
    double objective = 0;
    nlohmann::json per_folder = nlohmann::json::array();
    std::string line;
    for (const auto& sp : sources) {
      const ValFigures v = validate(net, *sp, graph, *layout3);
      objective += v.mpjpe_mm / static_cast<double>(sources.size());
      per_folder.push_back({{"folder", sp->folder}, {"val_mpjpe_mm", v.mpjpe_mm}, {"val_accel", v.accel}, {"val_noisy_mpjpe_mm", v.noisy_mpjpe_mm},
                          {"val_bone_std", v.bone_std}, {"val_noisy_bone_std", v.noisy_bone_std}});
      line += fmt::format("  {} mpjpe {:.1f} (noisy {:.1f}) accel {:.2f} bone std {:.1f} (noisy {:.1f})", std::filesystem::path(sp->folder).filename().string(),
                          v.mpjpe_mm, v.noisy_mpjpe_mm, v.accel, v.bone_std, v.noisy_bone_std);
    }
    const bool improved = run.record(epoch, objective);
    const double seconds = run.seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.history.push_back({{"epoch", epoch + 1}, {"loss", s_loss / o.steps}, {"pos", s_pos / o.steps}, {"acc", s_acc / o.steps},
                           {"val_objective", objective}, {"validation", per_folder}});
    bar.log(fmt::format("epoch {:4d}  loss {:.5f}  | val{}{}", epoch + 1, s_loss / o.steps, line, improved ? " *" : ""));
    if (improved) {
      AgnosticModel m;
      m.net = net;
      m.keypoints = true;
      m.tta = false;
      m.sidecar = {{"kind", "mdn-denoiser"}, {"format_version", 2}, {"agnostic", true}, {"domain", "keypoints"}, {"config", cfg.to_json()},
                   {"inference", {{"tta", m.tta}}}, {"trained_layout", o.keypoints}};
      m.sidecar["command"] = o.command_line;
      m.sidecar["training"] = {{"optimizer", o.optimizer}, {"lr", o.lr}, {"schedule", o.schedule}, {"batch", o.batch}, {"steps", o.steps},
                               {"epochs", o.epochs}, {"best_epoch", run.best_epoch}, {"seed", o.seed}, {"threads", o.threads},
                               {"augment", o.augment}, {"two_d_share", o.two_d_share}, {"layout_share", o.layout_share}, {"weights", {{"acc", o.w_acc}}},
                               {"validation_noise", describe(scaled_estimator(kValidationNoiseScale, 1.0))}};
      if (init) m.sidecar["training"]["init"] = o.init;
      nlohmann::json data = nlohmann::json::array();
      for (const auto& s : sources) data.push_back({{"folder", s->folder}, {"train_clips", s->train.size()}, {"train_frames", s->frames}});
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
