// mdn demo [--out DIR]: the README's main command. A test-split clip of the shared data (or, when
// the data is absent, a clip synthesised by decoding a smooth latent trajectory of the shipped
// prior), the paper's noise, every shipped method and the best classical filter, and the report.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mdn/core/motion_analysis.hpp"
#include "mdn/data/dataset.hpp"
#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "mdn/util/progress.hpp"
#include "mdn/viz/report.hpp"
#include "method_context.hpp"
#ifdef MDN_WITH_TORCH
#include "mdn/learned/prior_cache.hpp"
#endif

namespace mdn::cli {

namespace fs = std::filesystem;

namespace {

// The best classical filter of docs/results.md (paper protocol, parameters chosen on validation).
const char* kBestClassical = "laplacian:lambda=0.5";

std::string shared_data() {
  if (const char* env = std::getenv("MDN_DATA")) return env;
  return std::string(MDN_SOURCE_DIR) + "/../shared/data";
}

#ifdef MDN_WITH_TORCH
// A clip of the prior's own skeleton: its body pose decoded from a latent trajectory made of a
// few slow sinusoids around the origin (the prior's typical poses), root walking forward.
Motion synthesised_clip(const MethodRegistry& registry) {
  auto prior = shared_prior("", ModelStore{registry.models_dir(), registry.cache()});
  const int T = 180, L = prior->latent_dim();
  Eigen::MatrixXd z(T, L);
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < L; ++k) z(t, k) = (k < 6 ? 0.9 : 0.25) * std::sin(2 * M_PI * (0.8 + 0.1 * k) * t / prior->fps + 0.7 * k);
  const PoseMatrix pose = prior->decode(z);
  Motion m(prior->skeleton, prior->fps, T);
  for (int t = 0; t < T; ++t)
    for (int j = 0; j < m.num_joints(); ++j) m.rotation(t, j) = prior->fixed_rotations[j];
  set_body_pose(m, prior->body_joints, pose);
  const double h = prior->skeleton.rest_height();
  for (int t = 0; t < T; ++t) m.translation(t, 0) = prior->skeleton.joint(0).offset + Vec3(0, 0.55 * h, 0.004 * h * t);
  return m;
}
#endif

}  // namespace

void add_demo(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("demo", "Denoise a sample clip with every shipped method and write a report");
  struct Options {
    std::string out = "mdn_demo";
    double seconds = 8.0;
    unsigned long long seed = 1;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--out", opt->out, "Output folder")->capture_default_str();
  cmd->add_option("--seconds", opt->seconds, "Length of the sample, seconds")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "Noise seed")->capture_default_str();
  cmd->callback([opt, &cli] {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> notes;
    Motion clean;
    const std::string sample = shared_data() + "/cmu/02/02_05.bvh";
    if (fs::exists(sample)) {
      clean = prepare_motion(read_bvh(sample), DatasetOptions{});
      notes.push_back("Sample: " + fs::weakly_canonical(sample).string() + " (CMU subject 02, test split), 30 fps, " +
                      fmt::format("{:g}", opt->seconds) + " s from 1 s in (past the exporter's lead-in from the T-pose). The data used in this project was obtained from mocap.cs.cmu.edu.");
    } else {
#ifdef MDN_WITH_TORCH
      clean = synthesised_clip(cli.registry);
      notes.push_back("The shared data was not found, so this sample was synthesised: a smooth latent trajectory decoded by the shipped prior "
                      "(not captured motion).");
#else
      throw InputError(sample, "the shared data is absent and this build has no prior to synthesise a sample");
#endif
    }
    // cgspeed's CMU files blend from the reference T-pose into the take over their first frames
    // (joints turning at ~1000 deg/s); the demo starts one second in, past that lead-in.
    const int lead = fs::exists(sample) ? std::min(static_cast<int>(std::lround(clean.fps())), clean.num_frames() / 4) : 0;
    const int T = std::min(clean.num_frames() - lead, static_cast<int>(std::lround(opt->seconds * clean.fps())));
    clean = clean.slice(lead, lead + T);
    clean.drop_source();
    NoiseSpec noise;  // the paper's: i.i.d. N(0, 0.1) on the body pose
    std::vector<std::string> methods;
    for (const std::string m : {"mdn-denoiser", "lstm-sinusoid"})
      if (cli.registry.available(m)) methods.push_back(m);
    if (cli.registry.available("latent-interp-linear"))
      for (const std::string m : {"latent-interp-linear", "latent-descent", "sinusoid-dict"}) methods.push_back(m);
    methods.push_back(kBestClassical);
    ModelFlags flags;
    auto first = make_method(cli, methods.front(), flags);
    std::vector<int> joints = select_joints(*first, clean, {}, sample);
    const Motion noisy = noisy_motion(clean, joints, noise, opt->seed);
    notes.push_back(fmt::format("Noise: the paper's, {} (seed {}), on {} body joints; the root is kept.", describe(noise), opt->seed, joints.size()));
    fs::create_directories(opt->out);
    write_bvh(clean, opt->out + "/clean.bvh");
    write_bvh(noisy, opt->out + "/noisy.bvh");
    ReportInput in;
    in.clean = clean;
    in.noisy = noisy;
    in.joints = joints;
    in.notes = notes;
    Progress bar("demo", static_cast<long>(methods.size()), cli.quiet);
    for (size_t i = 0; i < methods.size(); ++i) {
      bar.update(static_cast<long>(i), methods[i]);
      auto d = make_method(cli, methods[i], flags);
      const auto s0 = std::chrono::steady_clock::now();
      Motion den = denoise_clip(*d, noisy, joints, ClipDenoiseOptions{true, false, {}});
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count();
      const std::string file = methods[i].substr(0, methods[i].find(':'));
      write_bvh(den, opt->out + "/" + file + ".bvh");
      in.denoised.push_back(den);
      in.labels.push_back(methods[i]);
      in.ms_per_clip.push_back(ms);
      bar.update(static_cast<long>(i + 1), methods[i]);
    }
    bar.finish();
    in.title = "mdn demo: " + fmt::format("{} frames", T);
    const ReportOutput r = write_report(in, opt->out);
    for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
    // Best learned row (lowest MPJPE) against the noisy input and the best classical filter.
    const ClipComparison* best = nullptr;
    const ClipComparison* filter = &r.rows.back();
    for (size_t i = 1; i + 1 < r.rows.size(); ++i)
      if (!best || r.rows[i].row.mpjpe_mm < best->row.mpjpe_mm) best = &r.rows[i];
    const bool learned = best != nullptr;
    if (!best) best = filter;
    const auto& nz = r.rows.front().row;
    fmt::print("report: {}\n", fs::absolute(r.html_path).string());
    fmt::print("{}: {}: MPJPE {:.1f} mm ({:+.0f}% vs noisy, {:+.0f}% vs {}), MSE {:.5f} ({:+.0f}% vs noisy, {:+.0f}% vs {}); {:.0f} s in all\n",
               learned ? "best learned" : "best (no learned method in this build)", best->row.method, best->row.mpjpe_mm, 100 * (best->row.mpjpe_mm / nz.mpjpe_mm - 1), 100 * (best->row.mpjpe_mm / filter->row.mpjpe_mm - 1),
               filter->row.method, best->row.mse, 100 * (best->row.mse / nz.mse - 1), 100 * (best->row.mse / filter->row.mse - 1), filter->row.method,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}

}  // namespace mdn::cli
