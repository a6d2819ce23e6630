#include "denoise_file.hpp"

#include <fmt/format.h>

#include <chrono>

#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/denoise/default_method.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/keypoint_files.hpp"

namespace mdn::cli {

MethodPicker::MethodPicker(const Cli& cli, const DenoiseFlags& flags) : cli_(cli), models_(flags.models) {
  if (!flags.method.empty()) given_ = make_method(cli, flags.method, flags.models);
}

const Method& MethodPicker::get(const Clip& clip, std::string* why) {
  why->clear();
  if (given_) return *given_;
  const DefaultChoice choice = choose_default_method(cli_.registry, clip);
  *why = " (default: " + choice.reason + ")";
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [spec, m] : defaults_)
    if (spec == choice.method) return *m;
  defaults_.emplace_back(choice.method, make_method(cli_, choice.method, models_));
  return *defaults_.back().second;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string pins_line(const KeepContactsReport& p) {
  return fmt::format("keep-contacts: {} foot points, in contact on {:.0f}% of their frames; foot skate there {:.2f} -> {:.2f} mm/frame{}",
                     p.points, p.point_frames ? 100.0 * p.contact_frames / p.point_frames : 0.0, p.skate_before_mm, p.skate_after_mm,
                     p.held_short ? fmt::format("; on {} of {} pinned leg-frames a held foot stood off its pin (short by up to {:.0f} mm: the leg too short or nearly straight)",
                                                p.held_short, p.frames_pinned, p.max_shortfall_mm)
                                  : "");
}

DenoiseFileReport denoise_file(const DenoiseFlags& flags, MethodPicker& methods, const std::string& in, const std::string& out) {
  DenoiseFileReport r;
  std::string why;
  if (is_keypoint_path(in)) {
    KeypointReadOptions o = flags.read.keypoints;
    o.limits = flags.read.options(false).limits;
    const KeypointFile kf = read_keypoints(in, o);
    r.warnings = kf.warnings;
    keypoint_format_of(out);  // a bad output name fails before the work
    const Method& method = methods.get(Clip(kf.clip), &why);
    const auto t0 = std::chrono::steady_clock::now();
    ClipDenoiseOptions ko;
    ko.fill_missing = flags.read.fill;
    ko.keep_contacts = flags.keep_contacts;
    KeepContactsReport pins;
    if (flags.keep_contacts) ko.contacts_report = &pins;
    const Clip result = denoise_clip(method, Clip(kf.clip), {}, ko, in);
    r.seconds = seconds_since(t0);
    if (flags.keep_contacts) r.pins = pins;
    write_keypoints(result.keypoints(), kf, out);
    r.method = method.name() + why;
    r.what = fmt::format("{} {}D points ({})", kf.clip.num_points(), kf.clip.dims(), kf.clip.layout().name());
    r.frames = kf.clip.num_frames();
    return r;
  }
  Motion clip = read_motion(in, flags.read.options(), &r.warnings);
  if (flags.read.fill) clip = fill_nonfinite(clip, in);
  const Method& method = methods.get(Clip(clip), &why);
  const std::vector<int> body = select_joints(method, clip, flags.joints, in);
  const auto t0 = std::chrono::steady_clock::now();
  ClipDenoiseOptions o{flags.keep_root, flags.keep_contacts, flags.feet};
  o.joints_by_motion = joints_chosen_by_motion(method, clip, flags.joints);
  KeepContactsReport pins;
  if (flags.keep_contacts) o.contacts_report = &pins;
  const Motion result = denoise_clip(method, clip, body, o, in);
  r.seconds = seconds_since(t0);
  if (flags.keep_contacts) r.pins = pins;
  write_motion(result, out);
  r.method = method.name() + why;
  r.what = fmt::format("{} joints", body.size());
  r.frames = clip.num_frames();
  return r;
}

}  // namespace mdn::cli
