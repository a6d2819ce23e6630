// mdn stream [IN] --lookahead L --method NAME: clean frames as they arrive on standard input (or
// from IN, optionally replayed at its frame rate with --rate) and write each one to standard
// output as soon as it is ready, flushed. A BVH (HIERARCHY, then one MOTION line per frame) comes
// out as a BVH, through the clip driver for streams (denoise/motion_stream.hpp); keypoints come as
// JSON lines, one frame per line: an array of points, each [x, y] or [x, y, z] with an optional
// confidence after, or null for a missing point (or an object holding that array as "keypoints"
// or "points"), and go out the same way. The input is never held whole. With --keep-contacts the
// feet of a BVH stream or of 3D keypoints of a layout with legs are pinned on contacts decided as
// frames arrive (feet/foot_pin_stream.hpp).
#include <fmt/format.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands.hpp"
#include "mdn/data/pose_vector.hpp"
#include "mdn/denoise/default_method.hpp"
#include "mdn/denoise/keypoint_stream.hpp"
#include "mdn/denoise/motion_stream.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/keypoint_files.hpp"
#include "mdn/io/number_format.hpp"
#include "method_context.hpp"
#include "read_options.hpp"

namespace mdn::cli {

namespace {

struct StreamOptions {
  std::string in = "-", method;
  int lookahead = 2;
  double rate = 0;
  bool keep_root = false, fill = false, keep_contacts = false;
  std::vector<std::string> joints, ankles;
  ReadFlags flags;
  ModelFlags models;
};

void write_out(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw std::runtime_error("stream: standard output could not be written");
}

// Paces the input at `rate` times its frame rate (0: as fast as it comes).
class Pacer {
 public:
  Pacer(double rate, double fps) : period_(rate > 0 ? 1.0 / (fps * rate) : 0) {}
  void wait(long frame) {
    if (period_ <= 0) return;
    if (frame == 0) start_ = std::chrono::steady_clock::now();
    std::this_thread::sleep_until(start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(frame * period_)));
  }

 private:
  double period_;
  std::chrono::steady_clock::time_point start_;
};

// The method string with the stream's lookahead where the method takes one and the string does not.
std::string at_lookahead(const Cli& cli, const std::string& text, int lookahead) {
  MethodSpec spec = MethodSpec::parse(text);
  const MethodInfo* info = cli.registry.find(spec.name);
  const auto has = [](const auto& list) { return std::any_of(list.begin(), list.end(), [](const auto& kv) { return kv.first == "lookahead"; }); };
  if (info && has(info->parameters) && !has(spec.params)) spec.params.emplace_back("lookahead", std::to_string(lookahead));
  return spec.text();
}

// The default: the learned streaming model for the CMU skeleton where it serves the clip, else
// the one for any skeleton at its rate where the skeleton looks human, else the best classical streaming filter at this
// lookahead (docs/streaming.md: One-Euro when causal, else the Kalman smoother).
std::string default_stream_method(const Cli& cli, const ClipDescription& desc, int lookahead, const ModelFlags& models) {
  if (desc.kind == ClipKind::Rotations)
    for (const std::string learned : {"mdn-stream", "mdn-agnostic-stream"}) {
      if (!cli.registry.available(learned)) continue;
      if (learned == "mdn-agnostic-stream" && !not_humanoid_reason(*desc.skeleton, candidate_body_joints(*desc.skeleton, 0)).empty()) continue;
      try {
        const auto m = make_method(cli, learned + ":lookahead=" + std::to_string(lookahead), models);
        if (m->requirements().check(desc).empty() && same_fps(m->requirements().fps, desc.fps)) return m->name();
      } catch (const InputError&) {  // no model for so short a lookahead
      }
    }
  return lookahead == 0 ? "one-euro" : "kalman:lookahead=" + std::to_string(lookahead);
}

std::unique_ptr<const Method> stream_method(const Cli& cli, const StreamOptions& o, const ClipDescription& desc) {
  const std::string text = o.method.empty() ? default_stream_method(cli, desc, o.lookahead, o.models) : at_lookahead(cli, o.method, o.lookahead);
  auto m = make_method(cli, text, o.models);
  if (!m->requirements().streams()) throw InputError("--method", m->name() + " does not stream (it needs the whole clip); `mdn methods` lists the streaming ones");
  return m;
}

struct Timing {
  long frames = 0;
  double total = 0, worst = 0;
  void add(double s) {
    ++frames;
    total += s;
    worst = std::max(worst, s);
  }
};

void stream_bvh(const Cli& cli, const StreamOptions& o, std::istream& in, const std::string& name, long lines_before) {
  BvhReadOptions ro;
  const MotionReadOptions mo = o.flags.options();
  ro.unit_mm = mo.unit_mm;
  ro.limits = mo.limits;
  BvhStreamReader reader(in, name, ro, lines_before);
  const Motion& header = reader.header();
  const auto method = stream_method(cli, o, header.description());
  MotionStream stream(*method, header.shared_skeleton(), header.fps(), o.joints, o.keep_root, name);
  if (o.keep_contacts) stream.keep_contacts(o.ankles);  // refuses a figure without legs before the header goes out
  write_out(format_bvh_header(header, reader.declared_frames()));
  BvhLineWriter lines(header.skeleton());
  Pacer pacer(o.rate, header.fps());
  std::vector<Motion> ready;
  const auto write_ready = [&] {
    std::string text;
    for (const Motion& m : ready) text += lines.line(m, 0) + "\n";
    ready.clear();
    if (!text.empty()) write_out(text);
  };
  Timing timing;
  long written = 0;
  Motion frame;
  for (long f = 0;; ++f) {
    pacer.wait(f);
    if (!reader.next(frame)) break;
    const auto t0 = std::chrono::steady_clock::now();
    stream.push(frame, ready);
    timing.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    written += static_cast<long>(ready.size());
    write_ready();
  }
  stream.flush(ready);
  written += static_cast<long>(ready.size());
  write_ready();
  if (!cli.quiet) {
    fmt::print(stderr, "stream: {} (lookahead {}), {} frames, {:.3f} ms per frame on average, {:.3f} ms at most\n", method->name(),
               method->requirements().lookahead, written, timing.frames ? 1000 * timing.total / timing.frames : 0.0, 1000 * timing.worst);
    if (written != reader.declared_frames())
      fmt::print(stderr, "stream: warning: the header declared {} frames and {} came; the output's 'Frames:' line says {}\n", reader.declared_frames(),
                 written, reader.declared_frames());
  }
}

// One frame of JSON-lines keypoints: the points array, where it was, and which points were missing.
struct KeypointLine {
  nlohmann::json doc;  // the line as read
  std::string key;     // "" when the line is the array itself
  std::vector<char> missing;
  std::vector<double> extra;  // per point: a confidence after the coordinates (NaN: none)
};

void stream_keypoints(const Cli& cli, const StreamOptions& o, std::istream& in, const std::string& name, long lines_before) {
  std::shared_ptr<const KeypointLayout> layout;
  std::unique_ptr<const Method> method;
  std::unique_ptr<Stream> stream;
  int P = 0, D = 0;
  const double fps = o.flags.keypoints.fps > 0 ? o.flags.keypoints.fps : 30.0;
  Pacer pacer(o.rate, fps);
  std::deque<KeypointLine> waiting;
  Timing timing;
  long line_no = lines_before, written = 0;
  std::vector<double> frame, out;
  const auto emit = [&](const double* est) {
    KeypointLine l = std::move(waiting.front());
    waiting.pop_front();
    std::string text = "[";
    for (int p = 0; p < P; ++p) {
      if (p) text += ",";
      if (l.missing[p] && !o.fill) {
        text += "null";
        continue;
      }
      text += "[";
      for (int d = 0; d < D; ++d) text += (d ? "," : "") + format_number(est[p * D + d]);
      if (!std::isnan(l.extra[p])) text += "," + format_number(l.extra[p]);
      text += "]";
    }
    text += "]";
    if (!l.key.empty()) {
      l.doc[l.key] = nullptr;
      std::string obj = l.doc.dump();
      const std::string marker = "\"" + l.key + "\":null";
      const size_t at = obj.find(marker);
      text = obj.substr(0, at) + "\"" + l.key + "\":" + text + obj.substr(at + marker.size());
    }
    write_out(text + "\n");
    ++written;
  };
  std::string text;
  for (long f = 0; std::getline(in, text);) {
    ++line_no;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    pacer.wait(f++);
    KeypointLine l;
    try {
      l.doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(name, line_no, std::string("not a JSON line (") + e.what() + ")");
    }
    if (l.doc.is_object()) l.key = l.doc.contains("keypoints") ? "keypoints" : l.doc.contains("points") ? "points" : "";
    const nlohmann::json& pts = l.doc.is_object() && !l.key.empty() ? l.doc.at(l.key) : l.doc;
    if (!pts.is_array() || (l.doc.is_object() && l.key.empty()))
      throw InputError(name, line_no, "expected an array of points (or an object with \"keypoints\" or \"points\")");
    if (!layout) {
      P = static_cast<int>(pts.size());
      if (P == 0) throw InputError(name, line_no, "a frame with no points");
      int width = 0;
      for (const auto& p : pts)
        if (p.is_array()) width = static_cast<int>(p.size());
      if (width < 2 || width > 4) throw InputError(name, line_no, "points must be [x, y] or [x, y, z], with an optional confidence after");
      D = o.flags.keypoints.dims ? o.flags.keypoints.dims : (width == 2 ? 2 : 3);
      layout = resolve_layout(o.flags.keypoints.layout, P, D, name);
      ClipDescription desc;
      desc.kind = ClipKind::Keypoints;
      desc.fps = fps;
      desc.layout = layout;
      method = stream_method(cli, o, desc);
      stream = std::make_unique<KeypointStream>(*method, layout, fps, name, o.keep_contacts);  // refuses what it cannot serve before a frame goes out
      frame.assign(static_cast<size_t>(P) * D, 0);
      out.assign(frame.size(), 0);
    }
    if (static_cast<int>(pts.size()) != P)
      throw InputError(name, line_no, "a frame of " + std::to_string(pts.size()) + " points; the stream's first frame had " + std::to_string(P));
    l.missing.assign(P, 0);
    l.extra.assign(P, std::numeric_limits<double>::quiet_NaN());
    for (int p = 0; p < P; ++p) {
      const auto& pt = pts[p];
      const bool is_null = pt.is_null();
      if (!is_null && (!pt.is_array() || (static_cast<int>(pt.size()) != D && static_cast<int>(pt.size()) != D + 1)))
        throw InputError(name, line_no, "point " + std::to_string(p) + ": expected " + std::to_string(D) + " coordinates (and an optional confidence) or null");
      for (int d = 0; d < D; ++d) {
        double v = std::numeric_limits<double>::quiet_NaN();
        if (!is_null) {
          if (!pt[d].is_number() && !pt[d].is_null()) throw InputError(name, line_no, "point " + std::to_string(p) + ": a coordinate that is not a number");
          if (pt[d].is_number()) v = pt[d].get<double>();
        }
        if (!std::isfinite(v)) v = std::numeric_limits<double>::quiet_NaN();
        l.missing[p] = l.missing[p] || std::isnan(v);
        frame[p * D + d] = v;
      }
      if (!is_null && static_cast<int>(pt.size()) == D + 1 && pt[D].is_number()) l.extra[p] = pt[D].get<double>();
    }
    waiting.push_back(std::move(l));
    const auto t0 = std::chrono::steady_clock::now();
    const bool got = stream->push(frame.data(), out.data());
    timing.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (got) emit(out.data());
  }
  if (stream)
    while (stream->flush(out.data())) emit(out.data());
  if (!cli.quiet && method)
    fmt::print(stderr, "stream: {} (lookahead {}) on {} {}D points ({}), {} frames, {:.3f} ms per frame on average, {:.3f} ms at most\n",
               method->name(), method->requirements().lookahead, P, D, layout->name(), written,
               timing.frames ? 1000 * timing.total / timing.frames : 0.0, 1000 * timing.worst);
}

}  // namespace

void add_stream(CLI::App& app, Cli& cli) {
  auto* cmd = app.add_subcommand("stream", "Denoise frames as they arrive: a BVH or JSON-lines keypoints on standard input, each frame written to standard output when ready");
  auto opt = std::make_shared<StreamOptions>();
  cmd->add_option("IN", opt->in, "Input (default -, standard input): a BVH, or JSON lines of keypoints (one frame per line)")->capture_default_str();
  cmd->add_option("--lookahead", opt->lookahead, "Frames a frame waits for the frames after it (0: causal); given to methods that take a lookahead")
      ->check(CLI::Range(0, 120))
      ->capture_default_str();
  cmd->add_option("--method", opt->method, "A streaming method (see `mdn methods`); default: the learned streaming model where it serves the clip, else one-euro (lookahead 0) or kalman");
  cmd->add_option("--rate", opt->rate, "Replay the input at this many times its frame rate (1: real time; 0: as fast as it comes)")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--joints", opt->joints, "Joints to denoise (default: the method's body joints, or every joint with three rotation channels once it moves)")->delimiter(',');
  cmd->add_flag("--keep-root", opt->keep_root, "Leave root translation and orientation as they are");
  cmd->add_flag("--keep-contacts", opt->keep_contacts,
                "Pin each foot while it touches the ground, on contacts decided on the input as it arrives (no later frame than the lookahead; docs/feet.md)");
  cmd->add_option("--ankles", opt->ankles, "With --keep-contacts: the ankle joints, where their names do not say foot/ankle/toe")->delimiter(',');
  cmd->add_flag("--fill", opt->fill, "Keypoints: write the estimate at missing points too (default: null, as they came)");
  add_read_flags(cmd, opt->flags, false);
  add_model_flags(cmd, opt->models);
  cmd->callback([opt, &cli] {
    std::ifstream file;
    std::istream* in = &std::cin;
    std::string name = "stdin";
    if (opt->in != "-") {
      file.open(opt->in, std::ios::binary);
      if (!file) throw InputError(opt->in, "cannot open the file");
      in = &file;
      name = opt->in;
    } else if (opt->rate > 0) {
      throw InputError("--rate", "replays a file: give the file (mdn stream FILE --rate 1)");
    }
    // What comes is told by its first character past blank space: a BVH's HIERARCHY, or a JSON frame.
    long lines_before = 0;
    for (int c = in->peek(); c != EOF && (std::isspace(c) || c == 0xEF || c == 0xBB || c == 0xBF); c = in->peek()) {
      if (in->get() == '\n') ++lines_before;
    }
    if (in->peek() == EOF) throw InputError(name, "the input is empty");
    if (in->peek() == '[' || in->peek() == '{') return stream_keypoints(cli, *opt, *in, name, lines_before);
    stream_bvh(cli, *opt, *in, name, lines_before);
  });
}

}  // namespace mdn::cli
