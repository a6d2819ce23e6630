// The C API (include/mdn/mdn.h) over the public C++ surface (include/mdn/mdn.hpp): each function
// checks its arguments, runs the C++ call, and turns an exception into a status and the calling
// thread's message.
#include "mdn/mdn.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "../shared_registry.hpp"
#include "mdn/mdn.hpp"

struct mdn_library {
  mdn::MethodRegistry registry;
};
struct mdn_clip {
  mdn::ClipFile file;
};
struct mdn_denoiser {
  const mdn_library* library;
  std::unique_ptr<const mdn::Method> method;
};
struct mdn_stream {
  std::unique_ptr<mdn::Stream> stream;
};

namespace {

thread_local std::string last_error;

struct ArgumentError : std::exception {
  explicit ArgumentError(std::string m) : message(std::move(m)) {}
  const char* what() const noexcept override { return message.c_str(); }
  std::string message;
};

template <typename F>
mdn_status guarded(const char* function, F&& body) {
  try {
    body();
    last_error.clear();
    return MDN_OK;
  } catch (const ArgumentError& e) {
    last_error = std::string(function) + ": " + e.message;
    return MDN_ERROR_ARGUMENT;
  } catch (const mdn::InputError& e) {
    last_error = e.what();
    return MDN_ERROR_INPUT;
  } catch (const std::invalid_argument& e) {  // a bad value the C++ API refuses (a frame rate, a size)
    last_error = e.what();
    return MDN_ERROR_INPUT;
  } catch (const std::bad_alloc&) {
    last_error = std::string(function) + ": out of memory";
    return MDN_ERROR_INTERNAL;
  } catch (const std::exception& e) {
    last_error = std::string("error: ") + e.what();
    return MDN_ERROR_INTERNAL;
  } catch (...) {
    last_error = std::string(function) + ": unknown error";
    return MDN_ERROR_INTERNAL;
  }
}

void need(const void* p, const char* what) {
  if (!p) throw ArgumentError(std::string(what) + " is NULL");
}

void copy_string(const std::string& s, char* buf, size_t size, size_t* needed) {
  if (needed) *needed = s.size() + 1;
  if (size == 0 && needed) return;  // asking for the length
  need(buf, "buf");
  if (size < s.size() + 1) throw ArgumentError("a buffer of " + std::to_string(size) + " bytes for a string of " + std::to_string(s.size() + 1));
  std::memcpy(buf, s.c_str(), s.size() + 1);
}

size_t values_of(const mdn::Clip& clip) {
  const size_t per_frame = clip.kind() == mdn::ClipKind::Keypoints
                               ? static_cast<size_t>(clip.keypoints().num_points()) * clip.keypoints().dims()
                               : static_cast<size_t>(clip.motion().num_joints()) * 4;
  return per_frame * clip.num_frames();
}

void check_count(const char* what, size_t count, size_t expected) {
  if (count != expected) throw ArgumentError(std::string(what) + " holds " + std::to_string(count) + " values, the clip has " + std::to_string(expected));
}

void check_positive(const char* what, int n) {
  if (n <= 0) throw ArgumentError(std::string(what) + " must be positive, not " + std::to_string(n));
}

// Whether na values at a and nb values at b share any byte.
template <typename A, typename B>
bool overlap(const A* a, size_t na, const B* b, size_t nb) {
  const char *pa = reinterpret_cast<const char*>(a), *pb = reinterpret_cast<const char*>(b);
  return pa < pb + nb * sizeof(B) && pb < pa + na * sizeof(A);
}

template <typename T>
void denoise_keypoints(const mdn_denoiser* denoiser, const T* in, double* out, int frames, int points, int dims, double fps,
                       const char* layout) {
  need(denoiser, "denoiser");
  need(in, "in");
  need(out, "out");
  check_positive("frames", frames);
  check_positive("points", points);
  if (dims != 2 && dims != 3) throw ArgumentError("dims must be 2 or 3, not " + std::to_string(dims));
  const size_t n = static_cast<size_t>(frames) * points * dims;
  if (overlap(in, n, out, n)) throw ArgumentError("in and out overlap");
  const auto l = mdn::resolve_layout(layout ? layout : "", points, dims, "keypoints");
  mdn::denoise_keypoint_array(*denoiser->method, in, out, frames, l, fps, false, "keypoints");
}

}  // namespace

extern "C" {

const char* mdn_version(void) { return mdn::version(); }
const char* mdn_last_error(void) { return last_error.c_str(); }

mdn_status mdn_library_open(const char* models_dir, mdn_library** out) {
  return guarded("mdn_library_open", [&] {
    need(out, "out");
    *out = new mdn_library{mdn::bindings::make_registry(models_dir ? models_dir : "")};
  });
}

void mdn_library_free(mdn_library* lib) { delete lib; }

mdn_status mdn_method_count(const mdn_library* lib, int* count) {
  return guarded("mdn_method_count", [&] {
    need(lib, "lib");
    need(count, "count");
    *count = static_cast<int>(lib->registry.all().size());
  });
}

mdn_status mdn_method_name(const mdn_library* lib, int index, char* buf, size_t size, size_t* needed) {
  return guarded("mdn_method_name", [&] {
    need(lib, "lib");
    const auto& all = lib->registry.all();
    if (index < 0 || index >= static_cast<int>(all.size()))
      throw ArgumentError("index " + std::to_string(index) + " outside 0.." + std::to_string(all.size() - 1));
    copy_string(all[index].name, buf, size, needed);
  });
}

mdn_status mdn_default_method(const mdn_library* lib, const mdn_clip* clip, char* buf, size_t size, size_t* needed) {
  return guarded("mdn_default_method", [&] {
    need(lib, "lib");
    need(clip, "clip");
    copy_string(mdn::choose_default_method(lib->registry, clip->file.clip).method, buf, size, needed);
  });
}

mdn_status mdn_clip_read(const char* path, mdn_clip** out) {
  return guarded("mdn_clip_read", [&] {
    need(path, "path");
    need(out, "out");
    *out = new mdn_clip{mdn::read_clip(path)};
  });
}

mdn_status mdn_clip_read_memory(const void* bytes, size_t size, const char* format, const char* name, mdn_clip** out) {
  return guarded("mdn_clip_read_memory", [&] {
    need(bytes, "bytes");
    need(format, "format");
    need(out, "out");
    *out = new mdn_clip{mdn::read_clip_memory(std::string_view(static_cast<const char*>(bytes), size), format, name ? name : "memory")};
  });
}

mdn_status mdn_clip_write(const mdn_clip* clip, const char* path) {
  return guarded("mdn_clip_write", [&] {
    need(clip, "clip");
    need(path, "path");
    mdn::write_clip(clip->file.clip, path, clip->file.source.get());
  });
}

void mdn_clip_free(mdn_clip* clip) { delete clip; }

mdn_status mdn_clip_get_info(const mdn_clip* clip, mdn_clip_info* info) {
  return guarded("mdn_clip_get_info", [&] {
    need(clip, "clip");
    need(info, "info");
    const mdn::Clip& c = clip->file.clip;
    const bool points = c.kind() == mdn::ClipKind::Keypoints;
    *info = mdn_clip_info{points ? MDN_KEYPOINTS : MDN_ROTATIONS, c.num_frames(), c.fps(),
                          points ? c.keypoints().num_points() : c.motion().num_joints(), points ? c.keypoints().dims() : 4};
  });
}

mdn_status mdn_clip_get_values(const mdn_clip* clip, double* out, size_t count) {
  return guarded("mdn_clip_get_values", [&] {
    need(clip, "clip");
    need(out, "out");
    const mdn::Clip& c = clip->file.clip;
    check_count("out", count, values_of(c));
    if (c.kind() == mdn::ClipKind::Keypoints) {
      std::copy(c.keypoints().data(), c.keypoints().data() + count, out);
      return;
    }
    const mdn::Motion& m = c.motion();
    for (int f = 0; f < m.num_frames(); ++f) mdn::write_pose(m, f, out + static_cast<size_t>(4) * m.num_joints() * f, nullptr);
  });
}

mdn_status mdn_clip_get_translations(const mdn_clip* clip, double* out, size_t count) {
  return guarded("mdn_clip_get_translations", [&] {
    need(clip, "clip");
    need(out, "out");
    const mdn::Clip& c = clip->file.clip;
    if (c.kind() != mdn::ClipKind::Rotations) throw ArgumentError("clip is keypoints: it has no translations");
    const mdn::Motion& m = c.motion();
    check_count("out", count, static_cast<size_t>(m.num_frames()) * m.num_joints() * 3);
    for (int f = 0; f < m.num_frames(); ++f)
      for (int j = 0; j < m.num_joints(); ++j, out += 3)
        for (int k = 0; k < 3; ++k) out[k] = m.translation(f, j)[k];
  });
}

mdn_status mdn_clip_item_name(const mdn_clip* clip, int index, char* buf, size_t size, size_t* needed) {
  return guarded("mdn_clip_item_name", [&] {
    need(clip, "clip");
    const mdn::Clip& c = clip->file.clip;
    const int n = c.kind() == mdn::ClipKind::Keypoints ? c.keypoints().num_points() : c.motion().num_joints();
    if (index < 0 || index >= n) throw ArgumentError("index " + std::to_string(index) + " outside 0.." + std::to_string(n - 1));
    copy_string(c.kind() == mdn::ClipKind::Keypoints ? c.keypoints().layout().point_names()[index] : c.motion().skeleton().joint(index).name,
                buf, size, needed);
  });
}

mdn_status mdn_denoiser_create(const mdn_library* lib, const char* method, mdn_denoiser** out) {
  return guarded("mdn_denoiser_create", [&] {
    need(lib, "lib");
    need(method, "method");
    need(out, "out");
    *out = new mdn_denoiser{lib, lib->registry.make(std::string(method))};
  });
}

void mdn_denoiser_free(mdn_denoiser* denoiser) { delete denoiser; }

mdn_status mdn_denoiser_name(const mdn_denoiser* denoiser, char* buf, size_t size, size_t* needed) {
  return guarded("mdn_denoiser_name", [&] {
    need(denoiser, "denoiser");
    copy_string(denoiser->method->name(), buf, size, needed);
  });
}

mdn_status mdn_denoiser_lookahead(const mdn_denoiser* denoiser, int* lookahead) {
  return guarded("mdn_denoiser_lookahead", [&] {
    need(denoiser, "denoiser");
    need(lookahead, "lookahead");
    *lookahead = denoiser->method->requirements().lookahead;
  });
}

mdn_status mdn_denoise_clip_with(const mdn_denoiser* denoiser, const mdn_clip* in, int options, mdn_clip** out) {
  return guarded("mdn_denoise_clip_with", [&] {
    need(denoiser, "denoiser");
    need(in, "in");
    need(out, "out");
    if (options & ~(MDN_KEEP_ROOT | MDN_KEEP_CONTACTS | MDN_FILL_MISSING)) throw ArgumentError("unknown option bits " + std::to_string(options));
    mdn::ClipDenoiseOptions o;
    o.keep_root = options & MDN_KEEP_ROOT;
    o.keep_contacts = options & MDN_KEEP_CONTACTS;
    o.fill_missing = options & MDN_FILL_MISSING;
    const std::string name = in->file.path.empty() ? "clip" : in->file.path;
    mdn::ClipFile result{mdn::denoise_clip(*denoiser->method, in->file.clip, {}, o, name), in->file.source, {}, in->file.path};
    *out = new mdn_clip{std::move(result)};
  });
}

mdn_status mdn_denoise_clip(const mdn_denoiser* denoiser, const mdn_clip* in, mdn_clip** out) {
  return mdn_denoise_clip_with(denoiser, in, 0, out);
}

mdn_status mdn_denoise_keypoints(const mdn_denoiser* denoiser, const double* in, double* out, int frames, int points, int dims,
                                 double fps, const char* layout) {
  return guarded("mdn_denoise_keypoints", [&] { denoise_keypoints(denoiser, in, out, frames, points, dims, fps, layout); });
}

mdn_status mdn_denoise_keypoints_float(const mdn_denoiser* denoiser, const float* in, double* out, int frames, int points, int dims,
                                       double fps, const char* layout) {
  return guarded("mdn_denoise_keypoints_float", [&] { denoise_keypoints(denoiser, in, out, frames, points, dims, fps, layout); });
}

mdn_status mdn_denoise_rotations_with(const mdn_denoiser* denoiser, const mdn_clip* skeleton, const double* in,
                                      const double* in_translations, double* out, double* out_translations, int frames, int joints,
                                      double fps, int options) {
  return guarded("mdn_denoise_rotations_with", [&] {
    need(denoiser, "denoiser");
    need(skeleton, "skeleton");
    need(in, "in");
    need(out, "out");
    if (options & ~(MDN_KEEP_ROOT | MDN_KEEP_CONTACTS)) throw ArgumentError("unknown option bits " + std::to_string(options));
    if (skeleton->file.clip.kind() != mdn::ClipKind::Rotations) throw ArgumentError("skeleton is a keypoint clip, not rotations on a skeleton");
    const auto& sk = skeleton->file.clip.motion().shared_skeleton();
    check_positive("frames", frames);
    if (joints != sk->num_joints()) throw ArgumentError("joints is " + std::to_string(joints) + ", the skeleton has " + std::to_string(sk->num_joints()));
    const size_t n = static_cast<size_t>(frames) * joints * 4, nt = static_cast<size_t>(frames) * joints * 3;
    if (overlap(in, n, out, n)) throw ArgumentError("in and out overlap");
    if (out_translations && (overlap(out_translations, nt, out, n) || overlap(out_translations, nt, in, n) ||
                             (in_translations && overlap(out_translations, nt, in_translations, nt))))
      throw ArgumentError("out_translations overlaps another array");
    mdn::ClipDenoiseOptions o;
    o.keep_root = options & MDN_KEEP_ROOT;
    o.keep_contacts = options & MDN_KEEP_CONTACTS;
    const mdn::Motion r = mdn::denoise_pose_arrays(*denoiser->method, sk, in, in_translations, frames, fps, o, {}, "rotations");
    for (int f = 0; f < frames; ++f)
      mdn::write_pose(r, f, out + static_cast<size_t>(4) * joints * f, out_translations ? out_translations + static_cast<size_t>(3) * joints * f : nullptr);
  });
}

mdn_status mdn_denoise_rotations(const mdn_denoiser* denoiser, const mdn_clip* skeleton, const double* in, double* out, int frames,
                                 int joints, double fps) {
  return mdn_denoise_rotations_with(denoiser, skeleton, in, nullptr, out, nullptr, frames, joints, fps, 0);
}

mdn_status mdn_stream_open(const mdn_denoiser* denoiser, int channels, double fps, mdn_stream** out) {
  return guarded("mdn_stream_open", [&] {
    need(denoiser, "denoiser");
    need(out, "out");
    check_positive("channels", channels);
    mdn::TrackInfo info;
    info.kind = mdn::TrackKind::Coordinates;
    info.fps = mdn::check_fps(fps);
    info.name = "stream";
    *out = new mdn_stream{denoiser->method->open_stream(info, channels)};
  });
}

mdn_status mdn_stream_open_keypoints(const mdn_denoiser* denoiser, const char* layout, int dims, double fps, int options, mdn_stream** out) {
  return guarded("mdn_stream_open_keypoints", [&] {
    need(denoiser, "denoiser");
    need(layout, "layout");
    need(out, "out");
    if (dims != 2 && dims != 3) throw ArgumentError("dims is " + std::to_string(dims) + ", not 2 or 3");
    if (options & ~MDN_KEEP_CONTACTS) throw ArgumentError("unknown option bits " + std::to_string(options));
    *out = new mdn_stream{std::make_unique<mdn::KeypointStream>(*denoiser->method, mdn::layout_named(layout, dims, "layout"), mdn::check_fps(fps),
                                                                "keypoints", options & MDN_KEEP_CONTACTS)};
  });
}

mdn_status mdn_stream_open_rotations_with(const mdn_denoiser* denoiser, const mdn_clip* skeleton, double fps, int options, mdn_stream** out) {
  return guarded("mdn_stream_open_rotations_with", [&] {
    need(denoiser, "denoiser");
    need(skeleton, "skeleton");
    need(out, "out");
    if (options & ~(MDN_KEEP_ROOT | MDN_KEEP_CONTACTS | MDN_TRANSLATIONS)) throw ArgumentError("unknown option bits " + std::to_string(options));
    if (skeleton->file.clip.kind() != mdn::ClipKind::Rotations) throw ArgumentError("skeleton is a keypoint clip, not rotations on a skeleton");
    mdn::PoseStreamOptions o;
    o.translations = options & MDN_TRANSLATIONS;
    o.keep_root = options & MDN_KEEP_ROOT;
    o.keep_contacts = options & MDN_KEEP_CONTACTS;
    *out = new mdn_stream{std::make_unique<mdn::RotationStream>(*denoiser->method, skeleton->file.clip.motion().shared_skeleton(), mdn::check_fps(fps),
                                                                "rotations", o)};
  });
}

mdn_status mdn_stream_open_rotations(const mdn_denoiser* denoiser, const mdn_clip* skeleton, double fps, mdn_stream** out) {
  return mdn_stream_open_rotations_with(denoiser, skeleton, fps, 0, out);
}

void mdn_stream_free(mdn_stream* stream) { delete stream; }

mdn_status mdn_stream_push(mdn_stream* stream, const double* frame, double* out, int channels, int* ready) {
  return guarded("mdn_stream_push", [&] {
    need(stream, "stream");
    need(frame, "frame");
    need(out, "out");
    need(ready, "ready");
    if (channels != stream->stream->channels())
      throw ArgumentError("channels is " + std::to_string(channels) + ", the stream has " + std::to_string(stream->stream->channels()));
    *ready = stream->stream->push(frame, out) ? 1 : 0;
  });
}

mdn_status mdn_stream_flush(mdn_stream* stream, double* out, int channels, int* ready) {
  return guarded("mdn_stream_flush", [&] {
    need(stream, "stream");
    need(out, "out");
    need(ready, "ready");
    if (channels != stream->stream->channels())
      throw ArgumentError("channels is " + std::to_string(channels) + ", the stream has " + std::to_string(stream->stream->channels()));
    *ready = stream->stream->flush(out) ? 1 : 0;
  });
}

mdn_status mdn_stream_reset(mdn_stream* stream) {
  return guarded("mdn_stream_reset", [&] {
    need(stream, "stream");
    stream->stream->reset();
  });
}

}  // extern "C"
