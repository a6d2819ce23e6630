// mdn eval --data DIR --protocol paper|extended --methods a,b,...: the paper's section 6 table.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mdn/eval/evaluation.hpp"
#include "mdn/eval/keypoint_metrics.hpp"
#include "mdn/eval/keypoint_protocol.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/eval/clip_comparison.hpp"
#include "mdn/eval/seam_analysis.hpp"
#include "mdn/eval/keypoint_feet.hpp"
#include "method_context.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_eval(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("eval", "Measure methods on the evaluation protocol (PROTOCOL.md)");
  struct Options {
    EvalOptions o;
    std::string methods = "noisy,keyframe-linear,gaussian,savgol,butterworth,one-euro,laplacian";
    std::string json_out, csv_out, md_out;
    ModelFlags models;
    std::string clean, noisy;
    std::vector<std::string> denoised, labels, joints;
    ReadFlags flags;
    std::string keypoints, keypoint_noise = "estimator";
    double keypoint_sigma = -1, keypoint_scale = 1;
    int keypoint_dims = 3;
    bool seams = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--data", opt->o.data, "Folder of clips (PROTOCOL.md subject split)");
  cmd->add_option("--clean", opt->clean, "Instead of a protocol: measure given files against this clean clip");
  cmd->add_option("--noisy", opt->noisy, "With --clean: the noisy clip");
  cmd->add_option("--denoised", opt->denoised, "With --clean: denoised clips");
  cmd->add_option("--labels", opt->labels, "With --clean: names of the denoised clips")->delimiter(',');
  cmd->add_option("--joints", opt->joints, "With --clean: body joints (default: the clean clip's moving joints)")->delimiter(',');
  cmd->add_flag("--seams", opt->seams, "Instead of a protocol: denoise every test clip whole and compare the accel error within 5 frames of a window seam with elsewhere");
  cmd->add_option("--protocol", opt->o.protocol, "paper | extended")->capture_default_str();
  cmd->add_option("--methods", opt->methods, "Comma-separated methods; a method without parameters is tuned on validation")->capture_default_str();
  cmd->add_option("--seed", opt->o.seed, "Seed of the window draw and the noise")->capture_default_str();
  cmd->add_option("--windows", opt->o.windows, "Windows per table")->capture_default_str();
  cmd->add_option("--length", opt->o.length, "Frames per window")->capture_default_str();
  cmd->add_option("--tune-windows", opt->o.tune_windows, "Validation windows of the grid search (0: as many as --windows)")->capture_default_str();
  cmd->add_option("--tune", opt->o.tune_metric, "Metric the validation grid minimises: mse | mpjpe")->capture_default_str();
  cmd->add_option("--split", opt->o.split, "Split the methods are measured on: test | validation (to choose among models without test; the tuned filters are then measured on their tuning windows)")->capture_default_str();
  cmd->add_option("--noise-space", opt->o.noise_space, "auto | axis-angle | rotation: where the noise is added (auto: axis-angle on skeletons with aligned frames such as CMU's, R exp(e) on rotations otherwise, e.g. Bandai)")->capture_default_str();
  cmd->add_option("--streaming", opt->o.lookahead, "The streaming evaluation at this lookahead (frames): each method fed one frame at a time, frame t estimated from the frames up to t + LOOKAHEAD only (streaming methods: one-euro, kalman, savgol-online, butterworth-online)");
  cmd->add_flag("--keep-contacts", opt->o.keep_contacts, "Measure each method a second time with its output's feet pinned on the contacts detected on the noisy window (row METHOD +keep-contacts)");
  cmd->add_option("--json", opt->json_out, "Write the tables as JSON");
  cmd->add_option("--csv", opt->csv_out, "Write the tables as CSV");
  cmd->add_option("--markdown", opt->md_out, "Write the tables as markdown");
  add_model_flags(cmd, opt->models);
  add_read_flags(cmd, opt->flags);
  cmd->add_option("--keypoints", opt->keypoints, "Instead of rotations: measure on 3D keypoint tracks of this layout (h36m-17, coco-17) made from the clips");
  cmd->add_option("--keypoint-noise", opt->keypoint_noise, "With --keypoints: gaussian | estimator (mdn noise --help)")->capture_default_str();
  cmd->add_option("--keypoint-sigma", opt->keypoint_sigma, "With --keypoints: jitter sigma, mm (default: the noise model's)");
  cmd->add_option("--keypoint-scale", opt->keypoint_scale, "With --keypoints: the noise level, its jitter and drift times this (estimator at 1.5: an input MPJPE near 60 mm)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  const PinholeCamera camera;
  cmd->add_option("--keypoint-dims", opt->keypoint_dims,
                  fmt::format("With --keypoints: 3 (world, mm) or 2 (each window seen by a camera, f {:.0f} px, {:.0f} m away, at a random azimuth; "
                              "pixels, the noise imaged at {:.3f} px/mm)",
                              camera.focal_px, camera.distance_mm / 1000, camera.pixels_per_mm()))
      ->capture_default_str();
  cmd->callback([opt, &cli] {
    if (!opt->clean.empty() && is_keypoint_path(opt->clean)) {
      if (opt->noisy.empty()) throw InputError("--noisy", "needed with --clean");
      const KeypointFile c = read_keypoint_input(cli, opt->clean, opt->flags);
      const double unit = keypoint_unit(c.clip);
      const std::string u = c.clip.dims() == 2 ? "px" : unit == 1000 ? "mm" : "units";
      std::vector<std::string> files = {opt->noisy};
      files.insert(files.end(), opt->denoised.begin(), opt->denoised.end());
      std::string md = fmt::format("### keypoint tracks measured against {} ({}, {} points, {}D, {} frames)\n\n", opt->clean, c.clip.layout().name(),
                                   c.clip.num_points(), c.clip.dims(), c.clip.num_frames());
      const KeypointFeet feet_of_clean = clean_feet_of(c.clip);  // 3D tracks of a layout with legs: the foot skate too
      md += fmt::format("| clip | MPJPE {0} | PA-MPJPE {0} | accel {0}/frame^2 | bone length std {0} |{1}\n|---|---|---|---|---|{2}\n", u,
                        feet_of_clean.empty() ? "" : " foot skate mm/frame |", feet_of_clean.empty() ? "" : "---|");
      nlohmann::json rows = nlohmann::json::array();
      for (size_t i = 0; i < files.size(); ++i) {
        const KeypointFile e = read_keypoint_input(cli, files[i], opt->flags);
        if (e.clip.num_points() != c.clip.num_points() || e.clip.dims() != c.clip.dims() || e.clip.num_frames() != c.clip.num_frames())
          throw InputError(files[i], fmt::format("has {} frames of {} {}D points, the clean track {} of {} {}D", e.clip.num_frames(), e.clip.num_points(),
                                                 e.clip.dims(), c.clip.num_frames(), c.clip.num_points(), c.clip.dims()));
        const std::string label = i == 0 ? "noisy" : (i - 1 < opt->labels.size() ? opt->labels[i - 1] : std::filesystem::path(files[i]).stem().string());
        const KeypointMetrics m = measure_keypoints(c.clip, e.clip, unit);
        md += fmt::format("| {} | {:.1f} | {:.1f} | {:.2f} | {:.2f} |", label, m.mpjpe, m.pa_mpjpe, m.accel, m.bone_std);
        nlohmann::json row = {{"method", label}, {"mpjpe", m.mpjpe}, {"pa_mpjpe", m.pa_mpjpe}, {"accel", m.accel}, {"bone_std", m.bone_std}, {"unit", u}};
        if (!feet_of_clean.empty()) {
          const FootMetrics feet = feet_of_clean.measure(e.clip);
          md += fmt::format(" {:.2f} |", feet.skate_mm);
          row["foot_skate_mm"] = feet.skate_mm;
        }
        md += "\n";
        rows.push_back(row);
      }
      md += fmt::format("\nThe clean track's own bone length std: {:.2f} {}.\n", measure_keypoints(c.clip, c.clip, unit).clean_bone_std, u);
      fmt::print("{}", md);
      if (!opt->json_out.empty()) write_json_file(opt->json_out, {{"protocol", "keypoints"}, {"clean", opt->clean}, {"rows", rows}});
      return;
    }
    if (!opt->clean.empty()) {
      if (opt->noisy.empty()) throw InputError("--noisy", "needed with --clean");
      const Motion c = read_input(cli, opt->clean, opt->flags, false);
      std::vector<int> js;
      if (opt->joints.empty()) {
        js = default_body_joints(c);
      } else {
        js = joints_by_name(c.skeleton(), opt->joints, opt->clean);
      }
      EvalTable t;
      t.title = "clips measured against " + opt->clean;
      t.spec.windows = 1;
      t.spec.length = c.num_frames();
      std::vector<std::string> files = {opt->noisy};
      files.insert(files.end(), opt->denoised.begin(), opt->denoised.end());
      for (size_t i = 0; i < files.size(); ++i) {
        const Motion m = read_input(cli, files[i], opt->flags, false);
        check_comparable(c, m, files[i]);
        const std::string label = i == 0 ? "noisy" : (i - 1 < opt->labels.size() ? opt->labels[i - 1] : std::filesystem::path(files[i]).stem().string());
        const ClipComparison cc = compare_clip(c, m, js, label);
        t.has_feet = cc.has_feet;
        t.rows.push_back(cc.row);
      }
      fmt::print("{}", markdown_table(t));
      opt->o.protocol = "clips";
      if (!opt->json_out.empty()) write_json_file(opt->json_out, tables_json({t}, opt->o));
      return;
    }
    if (opt->o.data.empty()) throw InputError("--data", "needed (or --clean with --noisy and --denoised)");
    opt->o.methods = split_methods(opt->methods);
    if (!opt->keypoints.empty()) {
      KeypointEvalOptions k;
      k.data = opt->o.data;
      k.layout = opt->keypoints;
      k.methods = opt->o.methods;
      k.seed = opt->o.seed;
      k.windows = opt->o.windows;
      k.length = opt->o.length;
      k.split = opt->o.split;
      k.registry = &cli.registry;
      k.context = method_context(opt->models);
      k.quiet = cli.quiet;
      try {
        k.noise = keypoint_noise_preset(opt->keypoint_noise);
      } catch (const std::invalid_argument& e) {
        throw InputError("--keypoint-noise", e.what());
      }
      k.noise_name = opt->keypoint_noise;
      if (opt->keypoint_sigma >= 0) k.noise.sigma = opt->keypoint_sigma;
      k.noise = scaled_keypoint_noise(k.noise, opt->keypoint_scale);
      k.dims = opt->keypoint_dims;
      k.keep_contacts = opt->o.keep_contacts;
      k.lookahead = opt->o.lookahead;
      const KeypointTable table = run_keypoint_evaluation(k);
      const std::string md = keypoint_markdown(table);
      fmt::print("{}", md);
      if (!opt->md_out.empty()) write_file_atomically(opt->md_out, md);
      if (!opt->json_out.empty()) {
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& r : table.rows) {
          nlohmann::json row = {{"method", r.method}, {"chosen", r.chosen}, {"mpjpe", r.metrics.mpjpe}, {"pa_mpjpe", r.metrics.pa_mpjpe},
                                {"accel", r.metrics.accel}, {"bone_std", r.metrics.bone_std}, {"affected_mpjpe", r.affected_mpjpe}, {"unit", table.unit}};
          if (table.has_feet)
            row.update({{"foot_skate_mm", r.feet.skate_mm}, {"skating", r.feet.skate_ratio}, {"penetration", r.feet.penetration},
                        {"penetration_mm", r.feet.penetration_mm}});
          rows.push_back(row);
        }
        nlohmann::json out = {{"protocol", "keypoints"}, {"title", table.title}, {"rows", rows}};
        if (table.has_feet)
          out.update({{"clean_foot_skate_mm", table.clean_feet.skate_mm}, {"noisy_contact_agreement", table.contacts.agreement()},
                      {"noisy_contact_recall", table.contacts.recall()}, {"noisy_contact_precision", table.contacts.precision()}});
        write_json_file(opt->json_out, out);
      }
      return;
    }
    if (opt->o.methods.empty()) throw InputError("--methods", "no method given");
    if (opt->o.tune_windows < 0) throw InputError("--tune-windows", "expected 0 or more windows");
    if (opt->o.lookahead < -1) throw InputError("--streaming", "expected a lookahead of 0 or more frames");
    if (opt->o.windows < 1 || opt->o.length < 3) throw InputError("--windows/--length", "need at least 1 window of 3 frames");
    opt->o.context = method_context(opt->models);
    opt->o.registry = &cli.registry;
    opt->o.quiet = cli.quiet;
    if (opt->seams) {
      const auto rows = run_seam_evaluation(opt->o);
      const std::string md = seam_markdown(rows);
      fmt::print("{}", md);
      if (!opt->md_out.empty()) write_file_atomically(opt->md_out, md);
      return;
    }
    const auto tables = run_evaluation(opt->o);
    std::string md;
    for (const auto& t : tables) md += markdown_table(t) + "\n";
    fmt::print("{}", md);
    if (!opt->json_out.empty()) write_json_file(opt->json_out, tables_json(tables, opt->o));
    if (!opt->csv_out.empty()) write_file_atomically(opt->csv_out, tables_csv(tables));
    if (!opt->md_out.empty()) write_file_atomically(opt->md_out, md);
  });
}

void add_methods(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("methods", "List the denoising methods and their parameters");
  cmd->callback([&cli] {
    for (const auto& m : cli.registry.all()) {
      std::string params;
      for (const auto& [k, v] : m.parameters) params += fmt::format(" {}={}", k, v);
      if (m.repairs_outliers) params += " repair=1";
      fmt::print("{:<20} {:<9} {}\n", m.name, m.family, m.description);
      if (!params.empty()) fmt::print("{:<20} {:<9} parameters:{}\n", "", "", params);
    }
    fmt::print("\nAny method also takes repair=1 (repair=0 where listed): its body poses first have held frames bridged and\n"
               "single-frame rotation spikes replaced (docs/models.md, \"Outlier repair\"); a repairing method does not stream.\n");
  });
}

}  // namespace mdn::cli
