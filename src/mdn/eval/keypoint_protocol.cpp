#include "mdn/eval/keypoint_protocol.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>

#include "mdn/data/dataset.hpp"
#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/eval/evaluation.hpp"
#include "mdn/eval/keypoint_feet.hpp"
#include "mdn/eval/keypoints_from_motion.hpp"
#include "mdn/eval/streaming_methods.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/feet/foot_metrics.hpp"
#include "mdn/feet/foot_pin_stream.hpp"
#include "mdn/feet/foot_rig.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/util/progress.hpp"

namespace mdn {

namespace {

struct KeypointWindow {
  Keypoints clean, noisy;
  std::vector<std::uint8_t> affected;
  KeypointFeet feet;            // 3D, a layout with legs: the clean window's foot points and contacts
  FootContacts noisy_contacts;  // detected on the noisy window (its missing points filled)
};

std::vector<KeypointWindow> windows_of(const std::vector<DatasetClip>& clips, const KeypointEvalOptions& o) {
  std::vector<Keypoints> tracks;
  std::vector<UpAxis> ups;
  std::vector<int> lengths;
  for (const auto& c : clips) {
    tracks.push_back(keypoints_from_motion(c.motion, o.layout, c.ref.path));
    if (o.dims == 2) ups.push_back(find_up_axis(c.motion, find_foot_rig(c.motion.skeleton(), {}, c.ref.path)));
    lengths.push_back(c.motion.num_frames());
  }
  std::vector<KeypointWindow> out;
  const auto refs = draw_windows(lengths, o.length, o.windows, o.seed);
  for (size_t i = 0; i < refs.size(); ++i) {
    KeypointWindow w;
    w.clean = tracks[refs[i].clip].slice(refs[i].start, refs[i].start + o.length);
    double unit = 1.0;
    if (o.dims == 2) {
      std::mt19937_64 rng(o.seed * 1000003ull + 29ull + i);
      PinholeCamera camera = o.camera;
      camera.azimuth_rad = std::uniform_real_distribution<double>(0.0, 2 * M_PI)(rng);
      w.clean = project_to_camera(w.clean, ups[refs[i].clip], camera);
      unit = 1.0 / camera.pixels_per_mm();
    }
    w.noisy = noisy_keypoints(w.clean, o.noise, unit, o.seed * 1000003ull + 17ull + i, &w.affected);
    w.feet = clean_feet_of(w.clean);
    if (!w.feet.empty()) w.noisy_contacts = detect_contacts(w.noisy, w.feet.rig, w.feet.unit_mm);
    out.push_back(std::move(w));
  }
  return out;
}

// One window's estimate added to a row's means over `windows` windows.
void add_window(KeypointRow& r, const KeypointWindow& w, const Keypoints& est, size_t windows, double* affected_sum) {
  const KeypointMetrics k = measure_keypoints(w.clean, est, 1.0);
  if (!w.feet.empty()) r.feet.add(w.feet.measure(est));
  r.metrics.mpjpe += k.mpjpe / windows;
  r.metrics.pa_mpjpe += k.pa_mpjpe / windows;
  r.metrics.accel += k.accel / windows;
  r.metrics.bone_std += k.bone_std / windows;
  r.metrics.clean_bone_std += k.clean_bone_std / windows;
  long n = 0;
  const double a = masked_mpjpe(w.clean, est, w.affected, 1.0, &n);
  *affected_sum += a * n;
  r.affected += n;
}

enum class Pins { None, Offline, Streamed };

// The method's row and, with pins, the row of its estimates with the feet pinned (offline, or as a
// stream at the method's lookahead pins them, with the contacts it decided against the clean ones
// added to `stream_contacts`): one run of the method per window serves both.
std::vector<KeypointRow> measure(const Method& m, const std::vector<KeypointWindow>& set, Pins pins = Pins::None,
                                 ContactAgreement* stream_contacts = nullptr) {
  std::vector<KeypointRow> rows(pins == Pins::None ? 1 : 2);
  rows[0].method = m.name();
  if (rows.size() > 1) rows[1].method = m.name() + kPinnedRowSuffix;
  std::vector<double> affected_sum(rows.size(), 0.0);
  for (const auto& w : set) {
    ClipDenoiseOptions fill;
    fill.fill_missing = true;  // missed detections are measured on the estimate the method makes of them
    const Keypoints est = denoise_clip(m, Clip(w.noisy), {}, fill, "evaluation window").keypoints();
    add_window(rows[0], w, est, set.size(), &affected_sum[0]);
    if (pins == Pins::None) continue;
    Keypoints pinned = est;
    if (!w.feet.empty() && pins == Pins::Streamed) {
      FootContacts decided;
      pinned = keep_contacts_streaming(est, w.noisy, w.feet.rig, m.requirements().lookahead, &decided);
      if (stream_contacts) stream_contacts->add(compare_contacts(decided, w.feet.contacts));
    } else if (!w.feet.empty()) {
      pinned = mdn::keep_contacts(est, w.feet.rig, w.noisy_contacts, w.feet.unit_mm);
    }
    add_window(rows[1], w, pinned, set.size(), &affected_sum[1]);
  }
  for (size_t i = 0; i < rows.size(); ++i) rows[i].affected_mpjpe = rows[i].affected ? affected_sum[i] / rows[i].affected : 0;
  return rows;
}

}  // namespace

KeypointTable run_keypoint_evaluation(const KeypointEvalOptions& o) {
  if (!o.registry) throw std::logic_error("run_keypoint_evaluation: no registry");
  if (o.dims != 2 && o.dims != 3) throw InputError("--keypoint-dims", fmt::format("must be 2 or 3, not {}", o.dims));
  const SplitClips clips = load_split_clips(o.data, true, o.quiet);
  if (o.split != "test" && o.split != "validation") throw InputError("--split", "expected test or validation, found '" + o.split + "'");
  const auto val = windows_of(clips.validation, o), test = o.split == "validation" ? val : windows_of(clips.test, o);
  if (val.empty() || test.empty())
    throw InputError(o.data, fmt::format("no {} clip is as long as the windows ({} frames)", val.empty() ? "validation" : "test", o.length));
  KeypointTable t;
  t.unit = o.dims == 2 ? "px" : "mm";
  for (const auto& w : test)
    if (!w.feet.empty()) {
      t.has_feet = true;
      t.clean_feet.add(w.feet.measure(w.clean));
      t.contacts.add(compare_contacts(w.noisy_contacts, w.feet.contacts));
    }
  const std::string seen = o.dims == 2 ? fmt::format("2D, px: a {:.0f} px camera {:.0f} m away at a random azimuth, the noise in mm at the subject x {:.3f} px/mm",
                                                      o.camera.focal_px, o.camera.distance_mm / 1000, o.camera.pixels_per_mm())
                                       : std::string("3D, mm");
  t.title = fmt::format("{} keypoints from {} ({}), {}: {} ({} {}windows of {} frames, seed {}){}", o.layout, o.data, seen, o.noise_name, describe(o.noise),
                        test.size(), o.split == "validation" ? "validation " : "", o.length, o.seed,
                        o.lookahead >= 0 ? ", streaming at lookahead " + std::to_string(o.lookahead) : "");
  Progress bar("eval keypoints", static_cast<long>(o.methods.size()), o.quiet);
  long step = 0;
  for (const auto& name : o.methods) {
    MethodSpec spec;
    try {
      spec = MethodSpec::parse(name);
    } catch (const std::invalid_argument& e) {
      throw InputError("--methods", e.what());
    }
    const MethodInfo* info = o.registry->find(spec.name);
    if (!info) o.registry->make(spec, o.context);  // the InputError naming the method
    MethodSpec use = spec;
    std::string chosen;
    const auto make = [&](const MethodSpec& s) { return make_at_lookahead(*o.registry, s, *info, o.lookahead, o.context); };
    if (spec.params.empty() && !info->grid.empty()) {
      double best = 1e300;
      std::string refused;
      for (const auto& g : info->grid) {
        const MethodSpec cand = MethodSpec::parse(spec.name + ":" + g);
        std::unique_ptr<const Method> m;
        try {
          m = make(cand);
        } catch (const InputError& e) {
          if (o.lookahead < 0) throw;  // streaming: a candidate that cannot run at this lookahead is left out
          if (refused.empty()) refused = e.what();
          continue;
        }
        const double v = measure(*m, val)[0].metrics.mpjpe;
        if (v < best) best = v, use = cand;
      }
      if (best == 1e300) throw InputError("--streaming", "no " + spec.name + " candidate runs at lookahead " + std::to_string(o.lookahead) + ": " + refused);
      chosen = at_lookahead(use, *info, o.lookahead).text();
    }
    const auto method = make(use);
    const Pins pins = !(o.keep_contacts && t.has_feet) ? Pins::None : o.lookahead >= 0 ? Pins::Streamed : Pins::Offline;
    ContactAgreement decided;
    for (KeypointRow& row : measure(*method, test, pins, &decided)) {
      row.chosen = chosen;
      t.rows.push_back(row);
    }
    if (pins == Pins::Streamed) t.stream_contacts.emplace(method->requirements().lookahead, decided);
    bar.update(++step, spec.name);
  }
  bar.finish();
  return t;
}

std::string keypoint_markdown(const KeypointTable& t) {
  const std::string& u = t.unit;
  std::string s = "### " + t.title + fmt::format("\n\n| method | MPJPE {0} | PA-MPJPE {0} | accel {0}/f^2 | bone length std {0} | affected MPJPE {0} |", u);
  if (t.has_feet) s += " foot skate mm/f | skating % | penetration % | depth mm |";
  s += t.has_feet ? "\n|---|---|---|---|---|---|---|---|---|---|\n" : "\n|---|---|---|---|---|---|\n";
  for (const auto& r : t.rows) {
    s += fmt::format("| {} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | {:.1f} |", r.method, r.metrics.mpjpe, r.metrics.pa_mpjpe, r.metrics.accel, r.metrics.bone_std,
                     r.affected_mpjpe);
    if (t.has_feet) s += fmt::format(" {:.2f} | {:.1f} | {:.1f} | {:.1f} |", r.feet.skate_mm, 100 * r.feet.skate_ratio, 100 * r.feet.penetration, r.feet.penetration_mm);
    s += "\n";
  }
  if (!t.rows.empty())
    s += fmt::format("\nThe clean windows' own bone length std: {:.2f} {}{}. Affected: the {} point-frames the noise swapped or missed.\n",
                     t.rows[0].metrics.clean_bone_std, u, u == "px" ? " (bones foreshorten as the body turns)" : "", t.rows[0].affected);
  if (t.has_feet)
    s += fmt::format("\nFeet (docs/feet.md; the layout's ankles, and toes where it has them): the clean windows skate {:.2f} mm/frame (skating {:.1f}%), with {:.1f}% of foot "
                     "point-frames in contact; the contacts detected on the noisy windows agree with the clean ones on {:.2f}% of point-frames (recall "
                     "{:.2f}%, precision {:.2f}%).\n",
                     t.clean_feet.skate_mm, 100 * t.clean_feet.skate_ratio, 100 * t.contacts.prevalence(), 100 * t.contacts.agreement(),
                     100 * t.contacts.recall(), 100 * t.contacts.precision());
  for (const auto& [l, a] : t.stream_contacts)
    s += fmt::format("\nWith --keep-contacts at lookahead {}, the contacts a stream decides as frames arrive (feet/foot_pin_stream.hpp) agree with the clean "
                     "ones on {:.1f}% of point-frames (recall {:.1f}%, precision {:.1f}%).\n",
                     l, 100 * a.agreement(), 100 * a.recall(), 100 * a.precision());
  std::string chosen;
  for (const auto& r : t.rows)
    if (!r.chosen.empty() && !is_pinned_row(r.method)) chosen += " `" + r.chosen + "`";
  if (!chosen.empty()) s += "\nChosen on the validation split (lowest MPJPE):" + chosen + "\n";
  return s;
}

}  // namespace mdn
