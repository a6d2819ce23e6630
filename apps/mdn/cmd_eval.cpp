// mdn eval --data DIR --protocol paper|extended --methods a,b,...: the paper's section 6 table.
#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "mdn/eval/evaluation.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/eval/clip_comparison.hpp"
#include "mdn/eval/seam_analysis.hpp"
#include "method_context.hpp"
#include "read_options.hpp"

namespace mdn::cli {

void add_eval(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Measure methods on the evaluation protocol (PROTOCOL.md)");
  static EvalOptions o;
  static std::string methods = "noisy,keyframe-linear,gaussian,savgol,butterworth,one-euro,laplacian";
  static std::string json_out, csv_out, md_out;
  static ModelFlags models;
  static std::string clean, noisy;
  static std::vector<std::string> denoised, labels, joints;
  static ReadFlags flags;
  static bool seams = false;
  cmd->add_option("--data", o.data, "Folder of clips (PROTOCOL.md subject split)");
  cmd->add_option("--clean", clean, "Instead of a protocol: measure given files against this clean clip");
  cmd->add_option("--noisy", noisy, "With --clean: the noisy clip");
  cmd->add_option("--denoised", denoised, "With --clean: denoised clips");
  cmd->add_option("--labels", labels, "With --clean: names of the denoised clips")->delimiter(',');
  cmd->add_option("--joints", joints, "With --clean: body joints (default: the clean clip's moving joints)")->delimiter(',');
  cmd->add_flag("--seams", seams, "Instead of a protocol: denoise every test clip whole and compare the accel error within 5 frames of a window seam with elsewhere");
  cmd->add_option("--protocol", o.protocol, "paper | extended")->capture_default_str();
  cmd->add_option("--methods", methods, "Comma-separated methods; a method without parameters is tuned on validation")->capture_default_str();
  cmd->add_option("--seed", o.seed, "Seed of the window draw and the noise")->capture_default_str();
  cmd->add_option("--windows", o.windows, "Windows per table")->capture_default_str();
  cmd->add_option("--length", o.length, "Frames per window")->capture_default_str();
  cmd->add_option("--tune-windows", o.tune_windows, "Validation windows of the grid search (0: as many as --windows)")->capture_default_str();
  cmd->add_option("--tune", o.tune_metric, "Metric the validation grid minimises: mse | mpjpe")->capture_default_str();
  cmd->add_option("--split", o.split, "Split the methods are measured on: test | validation (to choose among models without test; the tuned filters are then measured on their tuning windows)")->capture_default_str();
  cmd->add_option("--json", json_out, "Write the tables as JSON");
  cmd->add_option("--csv", csv_out, "Write the tables as CSV");
  cmd->add_option("--markdown", md_out, "Write the tables as markdown");
  add_model_flags(cmd, models);
  cmd->callback([] {
    if (!clean.empty()) {
      if (noisy.empty()) throw InputError("--noisy", "needed with --clean");
      const Motion c = read_input(clean, flags, false);
      std::vector<int> js;
      if (joints.empty()) {
        js = default_body_joints(c);
      } else {
        std::string missing;
        js = joints_by_name(c.skeleton(), joints, &missing);
        if (js.empty()) throw InputError(clean, "has no joint '" + missing + "'");
      }
      EvalTable t;
      t.title = "clips measured against " + clean;
      t.spec.windows = 1;
      t.spec.length = c.num_frames();
      std::vector<std::string> files = {noisy};
      files.insert(files.end(), denoised.begin(), denoised.end());
      for (size_t i = 0; i < files.size(); ++i) {
        const Motion m = read_input(files[i], flags, false);
        check_comparable(c, m, files[i]);
        const std::string label = i == 0 ? "noisy" : (i - 1 < labels.size() ? labels[i - 1] : std::filesystem::path(files[i]).stem().string());
        t.rows.push_back(compare_clip(c, m, js, label).row);
      }
      fmt::print("{}", markdown_table(t));
      o.protocol = "clips";
      if (!json_out.empty()) write_json_file(json_out, tables_json({t}, o));
      return;
    }
    if (o.data.empty()) throw InputError("--data", "needed (or --clean with --noisy and --denoised)");
    o.methods = split_methods(methods);
    if (o.methods.empty()) throw InputError("--methods", "no method given");
    if (o.tune_windows < 0) throw InputError("--tune-windows", "expected 0 or more windows");
    if (o.windows < 1 || o.length < 3) throw InputError("--windows/--length", "need at least 1 window of 3 frames");
    o.context = method_context(models);
    o.quiet = globals().quiet;
    if (seams) {
      const auto rows = run_seam_evaluation(o);
      const std::string md = seam_markdown(rows);
      fmt::print("{}", md);
      if (!md_out.empty()) write_file_atomically(md_out, md);
      return;
    }
    const auto tables = run_evaluation(o);
    std::string md;
    for (const auto& t : tables) md += markdown_table(t) + "\n";
    fmt::print("{}", md);
    if (!json_out.empty()) write_json_file(json_out, tables_json(tables, o));
    if (!csv_out.empty()) write_file_atomically(csv_out, tables_csv(tables));
    if (!md_out.empty()) write_file_atomically(md_out, md);
  });
}

void add_methods(CLI::App& app) {
  auto* cmd = app.add_subcommand("methods", "List the denoising methods and their parameters");
  cmd->callback([] {
    for (const auto& m : method_registry().all()) {
      std::string params;
      for (const auto& [k, v] : m.parameters) params += fmt::format(" {}={}", k, v);
      fmt::print("{:<20} {:<9} {}\n", m.name, m.family, m.description);
      if (!params.empty()) fmt::print("{:<20} {:<9} parameters:{}\n", "", "", params);
    }
  });
}

}  // namespace mdn::cli
