#include "mdn/eval/evaluation.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "mdn/eval/streaming_methods.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/util/progress.hpp"

namespace mdn {

std::vector<WindowSetSpec> protocol_specs(const std::string& protocol, unsigned long long seed, int windows, int length,
                                          std::vector<std::string>* titles) {
  std::vector<WindowSetSpec> out;
  auto add = [&](const NoiseSpec& n, const std::string& title) {
    WindowSetSpec s;
    s.windows = windows;
    s.length = length;
    s.noise = n;
    s.seed = seed;
    out.push_back(s);
    if (titles) titles->push_back(title);
  };
  if (protocol == "paper") {
    add(NoiseSpec{}, "paper protocol: i.i.d. Gaussian noise, sigma 0.1");
  } else if (protocol == "extended") {
    for (double s : {0.02, 0.05, 0.1, 0.2}) {
      NoiseSpec n;
      n.sigma = s;
      add(n, fmt::format("i.i.d. Gaussian noise, sigma {:g}", s));
    }
    for (NoiseKind k : {NoiseKind::Correlated, NoiseKind::Spikes, NoiseKind::Dropout}) {
      NoiseSpec n;
      n.kind = k;
      add(n, describe(n));
    }
  } else {
    throw InputError("--protocol", "expected paper or extended, found '" + protocol + "'");
  }
  return out;
}

namespace {

struct Candidate {
  std::string spec;
  bool tuned = false;
};

}  // namespace

SplitClips load_split_clips(const std::string& data, bool with_validation, bool quiet) {
  std::vector<ClipRef> train_refs, val_refs, test_refs;
  for (const auto& r : scan_clips(data)) (r.split == Split::Train ? train_refs : r.split == Split::Validation ? val_refs : test_refs).push_back(r);
  if (test_refs.empty()) throw InputError(data, "no clip falls in the test split");
  if (with_validation && val_refs.empty()) throw InputError(data, "no clip falls in the validation split");
  if (!with_validation) val_refs.clear();
  Progress load("loading clips", static_cast<long>(train_refs.size() + val_refs.size() + test_refs.size()), quiet);
  long done = 0;
  auto tick = [&](int, int) { load.update(++done); };
  SplitClips s;
  const DatasetOptions dopt;
  s.train = load_clips(train_refs, dopt, tick);
  s.validation = load_clips(val_refs, dopt, tick);
  s.test = load_clips(test_refs, dopt, tick);
  load.finish();
  s.joints = s.train.empty() ? select_moving_joints(s.test) : select_moving_joints(s.train);
  return s;
}

NoiseSpace evaluation_noise_space(const SplitClips& clips, const std::string& choice) {
  if (choice != "auto") {
    try {
      return parse_noise_space(choice);
    } catch (const std::invalid_argument& e) {
      throw InputError("--noise-space", std::string(e.what()) + " (or auto)");
    }
  }
  std::vector<const Motion*> ms;
  for (const auto& c : clips.train.empty() ? clips.test : clips.train) ms.push_back(&c.motion);
  return default_noise_space(ms, clips.joints);
}

std::vector<EvalTable> run_evaluation(const EvalOptions& o) {
  if (o.split != "test" && o.split != "validation") throw InputError("--split", "expected test or validation, got '" + o.split + "'");
  std::vector<std::string> titles;
  auto specs = protocol_specs(o.protocol, o.seed, o.windows, o.length, &titles);
  const SplitClips clips = load_split_clips(o.data, true, o.quiet);
  const NoiseSpace space = evaluation_noise_space(clips, o.noise_space);
  for (size_t t = 0; t < specs.size(); ++t) {
    specs[t].noise.space = space;
    if (space == NoiseSpace::Rotation) titles[t] += " on rotations, R exp(e) (MSE: squared geodesic angle / 3)";
    if (o.lookahead >= 0) titles[t] += ", streaming at lookahead " + std::to_string(o.lookahead);
  }
  const auto& val = clips.validation;
  const auto& test = clips.test;
  const std::vector<int>& joints = clips.joints;

  if (!o.registry) throw std::logic_error("run_evaluation: no method registry");
  std::vector<EvalTable> tables;
  const MethodRegistry& reg = *o.registry;
  for (size_t t = 0; t < specs.size(); ++t) {
    EvalTable table;
    table.title = titles[t];
    table.spec = specs[t];
    table.tune_metric = o.tune_metric;
    table.split = o.split;
    WindowSetSpec val_spec = specs[t];
    if (o.tune_windows > 0) val_spec.windows = o.tune_windows;
    const WindowSet vset = build_window_set(val, joints, val_spec);
    const bool measure_on_tuning_set = o.split == "validation" && val_spec.windows == specs[t].windows;
    const WindowSet other = measure_on_tuning_set ? WindowSet{} : build_window_set(o.split == "validation" ? val : test, joints, specs[t]);
    const WindowSet& tset = measure_on_tuning_set ? vset : other;
    table.has_feet = !tset.feet.empty();
    table.clean_feet = tset.clean_feet;
    table.contacts = tset.noisy_vs_clean_contacts;
    long steps = 0;
    for (const auto& m : o.methods) {
      const MethodSpec ms = MethodSpec::parse(m);
      const MethodInfo* info = reg.find(ms.name);
      steps += (info && ms.params.empty() && !info->grid.empty()) ? static_cast<long>(info->grid.size()) + 1 : 1;
    }
    Progress bar("eval " + std::to_string(t + 1) + "/" + std::to_string(specs.size()), steps, o.quiet);
    long step = 0;
    for (const auto& m : o.methods) {
      MethodSpec ms;
      try {
        ms = MethodSpec::parse(m);
      } catch (const std::invalid_argument& e) {
        throw InputError("--methods", e.what());
      }
      const MethodInfo* info = reg.find(ms.name);
      if (!info) reg.make(ms, o.context);  // the InputError naming the unknown method
      const bool grid_search = ms.params.empty() && !info->grid.empty();
      // Streaming: a method with a lookahead parameter runs at the table's lookahead.
      const auto make = [&](const MethodSpec& spec) { return make_at_lookahead(reg, spec, *info, o.lookahead, o.context); };
      const MethodRunOptions run{false, o.lookahead >= 0};
      std::string chosen;
      std::vector<std::pair<std::string, double>> scores;
      MethodSpec use = ms;
      if (grid_search) {
        double best = 1e300;
        std::string refused;
        for (const auto& g : info->grid) {
          MethodSpec cand = MethodSpec::parse(ms.name + ":" + g);
          std::unique_ptr<const Method> d;
          try {
            d = make(cand);
          } catch (const InputError& e) {
            // Streaming: a candidate that cannot run at this lookahead (a window shorter than it) is left out.
            if (o.lookahead < 0) throw;
            if (refused.empty()) refused = e.what();
            bar.update(++step, ms.name + " " + g);
            continue;
          }
          const MethodRow r = evaluate_method(*d, vset, run);
          const double score = o.tune_metric == "mpjpe" ? r.mpjpe_mm : r.mse;
          scores.emplace_back(g, score);
          if (score < best) {
            best = score;
            use = cand;
          }
          bar.update(++step, ms.name + " " + g);
        }
        if (scores.empty()) throw InputError("--streaming", "no " + ms.name + " candidate runs at lookahead " + std::to_string(o.lookahead) + ": " + refused);
        chosen = at_lookahead(use, *info, o.lookahead).text();
      }
      const auto d = make(use);
      for (MethodRow& row : evaluate_method_rows(*d, tset, MethodRunOptions{o.keep_contacts, run.streaming})) {
        row.chosen_on_validation = chosen;
        row.validation_scores = scores;
        table.rows.push_back(row);
        bar.log(fmt::format("  {:<40} MSE {:.5f}  MPJPE {:.1f} mm  accel {:.2f}  skate {:.2f} mm/f  {:.2f} ms/clip", row.method, row.mse, row.mpjpe_mm,
                            row.accel, row.feet.skate_mm, row.ms_per_clip));
      }
      bar.update(++step, ms.name);
    }
    bar.finish();
    tables.push_back(std::move(table));
  }
  return tables;
}

std::string markdown_table(const EvalTable& t) {
  const MethodRow* gauss = nullptr;
  for (const auto& r : t.rows)
    if (r.method.rfind("gaussian", 0) == 0) {
      if (!gauss || r.mse < gauss->mse) gauss = &r;
    }
  std::string s = "### " + t.title + fmt::format(" ({} windows of {} frames, seed {}{})\n\n", t.spec.windows, t.spec.length, t.spec.seed,
                                                 t.split == "test" ? "" : ", " + t.split + " split");
  s += "| method | MSE | grad | lap | MPJPE mm | accel mm/f^2 | MPJPE p95 | MPJPE max | worst window MPJPE | ms/clip |";
  const bool edges = t.has_feet && t.contacts.point_frames > 0;  // protocol tables: contacts of the noisy windows
  if (t.has_feet) s += " foot skate mm/f | skating % | penetration % | depth mm |";
  if (edges) s += " leg accel at contact edges / elsewhere |";
  if (gauss) s += " MSE vs best Gaussian | MPJPE vs best Gaussian |";
  s += "\n|---|---|---|---|---|---|---|---|---|---|";
  if (t.has_feet) s += "---|---|---|---|";
  if (edges) s += "---|";
  if (gauss) s += "---|---|";
  s += "\n";
  for (const auto& r : t.rows) {
    s += fmt::format("| {} | {:.5f} | {:.5f} | {:.5f} | {:.1f} | {:.2f} | {:.1f} | {:.1f} | {:.1f} | {:.2f} |", r.method, r.mse, r.grad, r.lap,
                     r.mpjpe_mm, r.accel, r.mpjpe_p95, r.mpjpe_max, r.worst_window_mpjpe, r.ms_per_clip);
    if (t.has_feet)
      s += fmt::format(" {:.2f} | {:.1f} | {:.1f} | {:.1f} |", r.feet.skate_mm, 100 * r.feet.skate_ratio, 100 * r.feet.penetration, r.feet.penetration_mm);
    if (edges) s += fmt::format(" {:.2f} / {:.2f} |", r.accel_contact_edges, r.accel_away_from_edges);
    if (gauss)
      s += fmt::format(" {:+.1f}% | {:+.1f}% |", 100.0 * (r.mse / gauss->mse - 1), 100.0 * (r.mpjpe_mm / gauss->mpjpe_mm - 1));
    s += "\n";
  }
  if (edges)
    s += fmt::format(
        "\nFeet (docs/feet.md): the clean windows skate {:.2f} mm/frame (skating {:.1f}%), with {:.1f}% of foot point-frames in contact; the "
        "contacts detected on the noisy windows agree with the clean ones on {:.2f}% of point-frames (recall {:.2f}%, precision {:.2f}%).\n",
        t.clean_feet.skate_mm, 100 * t.clean_feet.skate_ratio, 100 * t.contacts.prevalence(), 100 * t.contacts.agreement(), 100 * t.contacts.recall(),
        100 * t.contacts.precision());
  std::map<int, ContactAgreement> streamed;  // by lookahead: what the streams decided (the same for every method of that lookahead)
  for (const auto& r : t.rows)
    if (r.stream_lookahead >= 0 && !streamed.count(r.stream_lookahead)) streamed[r.stream_lookahead] = r.stream_contacts;
  for (const auto& [l, a] : streamed)
    s += fmt::format(
        "{}With --keep-contacts at lookahead {}, the contacts a stream decides as frames arrive (feet/foot_pin_stream.hpp) agree with the "
        "clean ones on {:.1f}% of point-frames (recall {:.1f}%, precision {:.1f}%).\n",
        edges ? "" : "\n", l, 100 * a.agreement(), 100 * a.recall(), 100 * a.precision());
  bool any = false;
  for (const auto& r : t.rows)
    if (!r.chosen_on_validation.empty()) any = true;
  if (any) {
    // A +keep-contacts row is its method's, chosen once.
    s += "\nParameters chosen on the validation split (lowest " + std::string(t.tune_metric == "mpjpe" ? "MPJPE" : "MSE") + "):";
    for (const auto& r : t.rows)
      if (!r.chosen_on_validation.empty() && !is_pinned_row(r.method)) s += " `" + r.chosen_on_validation + "`";
    s += "\n\nValidation grid:\n\n";
    for (const auto& r : t.rows) {
      if (r.validation_scores.empty() || is_pinned_row(r.method)) continue;
      std::string line;
      for (const auto& [g, v] : r.validation_scores) line += fmt::format("{}`{}` {:.5g}", line.empty() ? "" : ", ", g, v);
      s += "- " + r.method.substr(0, r.method.find(':')) + ": " + line + "\n";
    }
  }
  return s;
}

nlohmann::json tables_json(const std::vector<EvalTable>& tables, const EvalOptions& o) {
  nlohmann::json out;
  out["protocol"] = o.protocol;
  out["seed"] = o.seed;
  out["data"] = o.data;
  out["split"] = o.split;
  nlohmann::json ts = nlohmann::json::array();
  for (const auto& t : tables) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : t.rows)
      rows.push_back({{"method", r.method}, {"mse", r.mse}, {"grad", r.grad}, {"lap", r.lap}, {"mpjpe_mm", r.mpjpe_mm},
                      {"accel", r.accel}, {"ms_per_clip", r.ms_per_clip}, {"mpjpe_p95_mm", r.mpjpe_p95}, {"mpjpe_max_mm", r.mpjpe_max},
                      {"worst_window_mpjpe_mm", r.worst_window_mpjpe}, {"chosen_on_validation", r.chosen_on_validation}, {"validation_scores", r.validation_scores},
                      {"foot_skate_mm", r.feet.skate_mm}, {"foot_skating_ratio", r.feet.skate_ratio}, {"penetration", r.feet.penetration},
                      {"penetration_mm", r.feet.penetration_mm}, {"leg_accel_contact_edges", r.accel_contact_edges},
                      {"leg_accel_away_from_edges", r.accel_away_from_edges}});
    for (size_t i = 0; i < t.rows.size(); ++i)
      if (const MethodRow& r = t.rows[i]; r.worst_window >= 0)
        rows[i]["worst_window"] = {{"index", r.worst_window}, {"clip", r.worst_window_clip}, {"start_frame", r.worst_window_start}};
    nlohmann::json tj = {{"title", t.title}, {"noise", describe(t.spec.noise)}, {"windows", t.spec.windows}, {"length", t.spec.length}, {"rows", rows}};
    if (t.has_feet)
      tj["feet"] = {{"clean_foot_skate_mm", t.clean_feet.skate_mm}, {"clean_foot_skating_ratio", t.clean_feet.skate_ratio},
                    {"contact_share", t.contacts.prevalence()}, {"noisy_contact_agreement", t.contacts.agreement()},
                    {"noisy_contact_recall", t.contacts.recall()}, {"noisy_contact_precision", t.contacts.precision()}};
    ts.push_back(tj);
  }
  out["tables"] = ts;
  if (!tables.empty()) out["rows"] = ts[0]["rows"];
  return out;
}

std::string tables_csv(const std::vector<EvalTable>& tables) {
  std::string s =
      "table,noise,method,mse,grad,lap,mpjpe_mm,accel,ms_per_clip,mpjpe_p95_mm,mpjpe_max_mm,worst_window_mpjpe_mm,chosen_on_validation,"
      "foot_skate_mm,foot_skating_ratio,penetration,penetration_mm,leg_accel_contact_edges,leg_accel_away_from_edges\n";
  for (size_t i = 0; i < tables.size(); ++i)
    for (const auto& r : tables[i].rows)
      s += fmt::format("{},\"{}\",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", i, describe(tables[i].spec.noise), r.method, r.mse, r.grad, r.lap,
                       r.mpjpe_mm, r.accel, r.ms_per_clip, r.mpjpe_p95, r.mpjpe_max, r.worst_window_mpjpe, r.chosen_on_validation, r.feet.skate_mm,
                       r.feet.skate_ratio, r.feet.penetration, r.feet.penetration_mm, r.accel_contact_edges, r.accel_away_from_edges);
  return s;
}

}  // namespace mdn
