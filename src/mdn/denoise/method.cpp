#include "mdn/denoise/method.hpp"

#include <cstdio>
#include <vector>

#include "mdn/core/clip_description.hpp"
#include "mdn/denoise/stream_run.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

void Method::check_track(const TrackInfo& info, Eigen::Index channels) const {
  const MethodRequirements& r = requirements();
  if (!r.any_channels && info.kind != TrackKind::BodyPose) throw InputError(info.name, name() + " denoises body poses only");
  if (info.kind == TrackKind::Coordinates && !r.accepts(ClipKind::Keypoints)) throw InputError(info.name, name() + " does not take keypoints");
  if (info.kind == TrackKind::BodyPose && !info.joints.empty() && channels != 3 * static_cast<Eigen::Index>(info.joints.size()))
    throw InputError(info.name, "the body pose has " + std::to_string(channels) + " values per frame for " + std::to_string(info.joints.size()) +
                                    " joints");
  if (info.kind == TrackKind::BodyPose && !r.joints.empty()) {
    if (channels != 3 * static_cast<Eigen::Index>(r.joints.size()))
      throw InputError(info.name, name() + ": the pose has " + std::to_string(channels) + " values per frame, the model expects " +
                                      std::to_string(3 * r.joints.size()));
    if (info.skeleton && !info.joints.empty())
      for (size_t k = 0; k < r.joints.size(); ++k)
        if (info.skeleton->joint(info.joints[k]).name != r.joints[k])
          throw InputError(info.name, name() + ": pose column " + std::to_string(3 * k) + " is joint '" + info.skeleton->joint(info.joints[k]).name +
                                          "', the model expects '" + r.joints[k] + "'");
  }
  const double rate = info.fps;
  if (r.min_fps > 0 && !(rate > r.min_fps))
    throw InputError(info.name, (r.min_fps_reason.empty() ? name() + " needs a higher frame rate" : r.min_fps_reason) + " (the track runs at " +
                                    std::to_string(rate) + " fps)");
}

void Method::denoise(const TrackView& in, TrackSpan out, const TrackInfo& info) const {
  if (out.rows() != in.rows() || out.cols() != in.cols()) throw std::logic_error(name() + ": output span of another shape than the input");
  check_track(info, in.cols());
  run(in, out, info);
}

Track Method::denoise(const Track& in, const TrackInfo& info) const {
  check_track(info, in.cols());
  Track out = run_track(in, info);
  if (out.rows() != in.rows() || out.cols() != in.cols()) throw std::logic_error(name() + " returned a track of another shape");
  return out;
}

Track Method::run_track(const Track& in, const TrackInfo& info) const {
  Track out(in.rows(), in.cols());
  run(view_of(in), span_of(out), info);
  return out;
}

namespace {

std::string fps_text(double fps) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", fps);
  return b;
}

}  // namespace

void Method::require_stream(double fps, const std::string& stream) const {
  const MethodRequirements& req = requirements();
  if (!req.streams()) throw InputError(stream, name() + " does not stream (it needs the whole clip); `mdn methods` lists the streaming ones");
  if (req.fps > 0 && !same_fps(req.fps, fps))
    throw InputError(stream, name() + " runs at " + fps_text(req.fps) + " fps and this stream is at " + fps_text(fps) +
                                 " fps; a stream is not resampled: give one at its rate, or a classical method");
}

std::unique_ptr<Stream> Method::open_stream(const TrackInfo& info, int channels) const {
  if (!requirements().streams()) throw InputError(info.name, name() + " does not stream: it needs the whole clip (or window) at once");
  check_track(info, channels);
  return make_stream(info, channels);
}

void Method::run(const TrackView& in, TrackSpan out, const TrackInfo& info) const {
  const auto stream = make_stream(info, static_cast<int>(in.cols()));
  if (!stream) throw std::logic_error(name() + " has neither an offline run nor a stream");
  push_frames(*stream, name(), in, out, info.name);
}

std::unique_ptr<Stream> Method::make_stream(const TrackInfo&, int) const { return nullptr; }

}  // namespace mdn
