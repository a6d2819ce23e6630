// The Python module `mdn` (pybind11) over the public C++ surface (include/mdn/mdn.hpp).
//
// Contract. `read`, `write`, `denoise`, `methods`, `default_method`, `stream`; `Clip` wraps a clip
// as read (either kind, with what its writer needs). Arrays are numpy, row-major: keypoints
// (frames, points, 2 or 3), NaN for a missing point; rotations (frames, joints, 4) quaternions
// w, x, y, z, with translations (frames, joints, 3) where given (then returned beside them). mdn computes in float64: a C-contiguous float64 array is read in place, any other
// is converted once; results are new float64 arrays, or keypoints go into `out=`. Methods are made
// once per method string and kept. Bad input raises mdn.InputError (a
// ValueError) with the mdn command's one-line message. The GIL is released while a method runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>
#include <string>
#include <vector>

#include "../shared_registry.hpp"
#include "mdn/mdn.hpp"

namespace py = pybind11;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The registry, and the methods made from it by their strings: a configured method is const and
// serves any thread, so a script that calls denoise in a loop does not rebuild it every time.
struct Library {
  mdn::MethodRegistry registry;
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const mdn::Method>> methods;
};

Library& library() {
  static Library lib{mdn::bindings::make_registry(""), {}, {}};
  return lib;
}

std::shared_ptr<const mdn::Method> make_method(const std::string& spec) {
  Library& lib = library();
  std::lock_guard<std::mutex> lock(lib.mutex);
  if (auto it = lib.methods.find(spec); it != lib.methods.end()) return it->second;
  if (lib.methods.size() >= 64) lib.methods.clear();  // a parameter sweep: keep the cache small
  std::shared_ptr<const mdn::Method> m = lib.registry.make(spec);
  lib.methods.emplace(spec, m);
  return m;
}

std::string clip_name(const mdn::ClipFile& c) { return c.path.empty() ? "clip" : c.path; }

py::array_t<double> rotations_of(const mdn::Motion& m) {
  py::array_t<double> out({m.num_frames(), m.num_joints(), 4});
  double* p = out.mutable_data();
  for (int f = 0; f < m.num_frames(); ++f)
    for (int j = 0; j < m.num_joints(); ++j, p += 4) {
      const mdn::Quat& q = m.rotation(f, j);
      p[0] = q.w(), p[1] = q.x(), p[2] = q.y(), p[3] = q.z();
    }
  return out;
}

py::array_t<double> translations_of(const mdn::Motion& m) {
  py::array_t<double> out({m.num_frames(), m.num_joints(), 3});
  double* p = out.mutable_data();
  for (int f = 0; f < m.num_frames(); ++f)
    for (int j = 0; j < m.num_joints(); ++j, p += 3)
      for (int c = 0; c < 3; ++c) p[c] = m.translation(f, j)[c];
  return out;
}

py::array_t<double> values_of(const mdn::Clip& c) {
  if (c.kind() == mdn::ClipKind::Rotations) return rotations_of(c.motion());
  const mdn::Keypoints& k = c.keypoints();
  py::array_t<double> out({k.num_frames(), k.num_points(), k.dims()});
  std::copy(k.data(), k.data() + static_cast<size_t>(k.num_frames()) * k.num_points() * k.dims(), out.mutable_data());
  return out;
}

std::vector<std::string> names_of(const mdn::Clip& c) {
  if (c.kind() == mdn::ClipKind::Keypoints) return c.keypoints().layout().point_names();
  std::vector<std::string> out;
  for (int j = 0; j < c.motion().num_joints(); ++j) out.push_back(c.motion().skeleton().joint(j).name);
  return out;
}

void require_shape(const py::array& a, int last_min, int last_max, const char* what) {
  if (a.ndim() != 3 || a.shape(2) < last_min || a.shape(2) > last_max)
    throw mdn::InputError("array", std::string("expected ") + what + ", found shape (" +
                                       [&] {
                                         std::string s;
                                         for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
                                         return s;
                                       }() + ")");
}

mdn::ClipFile denoise_clip(const mdn::ClipFile& in, const std::optional<std::string>& method, bool keep_root, bool keep_contacts,
                           bool fill_missing, const std::vector<std::string>& joints) {
  const std::string spec = method ? *method : mdn::choose_default_method(library().registry, in.clip).method;
  const auto m = make_method(spec);
  mdn::ClipDenoiseOptions o;
  o.keep_root = keep_root;
  o.keep_contacts = keep_contacts;
  o.fill_missing = fill_missing;
  py::gil_scoped_release release;
  return mdn::ClipFile{mdn::denoise_clip(*m, in.clip, joints, o, clip_name(in)), in.source, {}, in.path};
}

// `a` is a C-contiguous float32 array (converted by the C++ call) or float64 (read in place).
template <typename T>
py::array_t<double> denoise_keypoints(const py::array_t<T, py::array::c_style | py::array::forcecast>& a, const std::optional<std::string>& method,
                                      double fps, const std::optional<std::string>& layout, bool fill_missing,
                                      std::optional<py::array_t<double>> into, bool keep_contacts = false) {
  const int F = static_cast<int>(a.shape(0)), P = static_cast<int>(a.shape(1)), D = static_cast<int>(a.shape(2));
  const auto l = mdn::resolve_layout(layout.value_or(""), P, D, "array");
  const std::string spec = method ? *method : mdn::choose_default_method(library().registry, mdn::Clip(mdn::Keypoints(l, fps, F))).method;  // the frame count decides too
  const auto m = make_method(spec);
  py::array_t<double> out = into ? *into : py::array_t<double>({F, P, D});
  if (into) {
    const bool fits = out.ndim() == 3 && out.shape(0) == F && out.shape(1) == P && out.shape(2) == D &&
                      (out.flags() & py::array::c_style) && out.writeable();
    if (!fits) throw mdn::InputError("out", "expected a writeable C-contiguous float64 array of the input's shape");
  }
  if (static_cast<const void*>(out.data()) == static_cast<const void*>(a.data()))
    throw mdn::InputError("out", "is the input array: the result goes to other memory");
  const T* in = a.data();
  double* o = out.mutable_data();
  py::gil_scoped_release release;
  if constexpr (std::is_same_v<T, double>) {
    mdn::ClipDenoiseOptions opts;
    opts.fill_missing = fill_missing;
    opts.keep_contacts = keep_contacts;
    mdn::denoise_keypoint_array(*m, in, o, F, l, fps, opts, "array");
  } else {
    mdn::denoise_keypoint_array(*m, in, o, F, l, fps, fill_missing, "array");
  }
  return out;
}

// Rotations (frames, joints, 4) of a skeleton's joints, denoised; with translations (frames,
// joints, 3) given, (rotations, translations).
py::object denoise_rotations(const Array& a, const mdn::ClipFile& skeleton, const std::optional<std::string>& method, double fps,
                             const std::vector<std::string>& joints, const std::optional<Array>& translations, bool keep_root,
                             bool keep_contacts) {
  if (skeleton.clip.kind() != mdn::ClipKind::Rotations) throw mdn::InputError("skeleton", "is a keypoint clip, not rotations on a skeleton");
  const mdn::Motion& sk = skeleton.clip.motion();
  require_shape(a, 4, 4, "rotations (frames, joints, 4): quaternions w, x, y, z");
  if (a.shape(1) != sk.num_joints())
    throw mdn::InputError("array", "has " + std::to_string(a.shape(1)) + " joints, the skeleton " + std::to_string(sk.num_joints()));
  const int F = static_cast<int>(a.shape(0)), J = sk.num_joints();
  if (translations) {
    require_shape(*translations, 3, 3, "translations (frames, joints, 3)");
    if (translations->shape(0) != F || translations->shape(1) != J)
      throw mdn::InputError("translations", "have " + std::to_string(translations->shape(0)) + " frames of " + std::to_string(translations->shape(1)) +
                                                " joints, the rotations " + std::to_string(F) + " of " + std::to_string(J));
  }
  const std::string spec = method ? *method : mdn::choose_default_method(library().registry, skeleton.clip).method;
  const auto m = make_method(spec);
  mdn::ClipDenoiseOptions o;
  o.keep_root = keep_root;
  o.keep_contacts = keep_contacts;
  std::optional<mdn::Motion> r;
  {
    py::gil_scoped_release release;
    r = mdn::denoise_pose_arrays(*m, sk.shared_skeleton(), a.data(), translations ? translations->data() : nullptr, F, fps, o, joints, "array");
  }
  py::array_t<double> out({F, J, 4});
  std::optional<py::array_t<double>> out_t;
  if (translations) out_t = py::array_t<double>({F, J, 3});
  for (int f = 0; f < F; ++f)
    mdn::write_pose(*r, f, out.mutable_data() + static_cast<size_t>(4) * J * f, out_t ? out_t->mutable_data() + static_cast<size_t>(3) * J * f : nullptr);
  if (out_t) return py::make_tuple(out, *out_t);
  return std::move(out);
}

// A stream over one method; keeps the method alive as long as the stream.
struct PyStream {
  std::shared_ptr<const mdn::Method> method;
  std::unique_ptr<mdn::Stream> stream;
  std::optional<py::array_t<double>> push(const Array& frame) {
    const int C = stream->channels();
    if (frame.size() != C) throw mdn::InputError("stream", "a frame of " + std::to_string(frame.size()) + " values, the stream has " + std::to_string(C));
    py::array_t<double> out(C);
    if (!stream->push(frame.data(), out.mutable_data())) return std::nullopt;
    return out;
  }
  std::optional<py::array_t<double>> flush() {
    py::array_t<double> out(stream->channels());
    if (!stream->flush(out.mutable_data())) return std::nullopt;
    return out;
  }
};

}  // namespace

PYBIND11_MODULE(mdn, m) {
  m.doc() = "mdn: remove noise and jitter from human motion (BVH, AMASS/SMPL npz, pose-estimator keypoints)";
  m.attr("__version__") = mdn::version();
  py::register_exception<mdn::InputError>(m, "InputError", PyExc_ValueError);

  py::class_<mdn::ClipFile>(m, "Clip", "A clip as read: rotations on a skeleton, or keypoints in a layout")
      .def_property_readonly("kind", [](const mdn::ClipFile& c) { return mdn::clip_kind_name(c.clip.kind()); })
      .def_property_readonly("frames", [](const mdn::ClipFile& c) { return c.clip.num_frames(); })
      .def_property_readonly("fps", [](const mdn::ClipFile& c) { return c.clip.fps(); })
      .def_property_readonly("names", [](const mdn::ClipFile& c) { return names_of(c.clip); }, "Joint or point names")
      .def_property_readonly("layout", [](const mdn::ClipFile& c) -> std::optional<std::string> {
        if (c.clip.kind() != mdn::ClipKind::Keypoints) return std::nullopt;
        return c.clip.keypoints().layout().name();
      })
      .def_property_readonly("values", [](const mdn::ClipFile& c) { return values_of(c.clip); },
                             "A copy: keypoints (frames, points, dims) or rotations (frames, joints, 4) w, x, y, z")
      .def_property_readonly("translations", [](const mdn::ClipFile& c) -> std::optional<py::array_t<double>> {
        if (c.clip.kind() != mdn::ClipKind::Rotations) return std::nullopt;
        return translations_of(c.clip.motion());
      }, "Rotations: each joint's local translation per frame (frames, joints, 3), file units")
      .def_property_readonly("warnings", [](const mdn::ClipFile& c) { return c.warnings; })
      .def("__repr__", [](const mdn::ClipFile& c) {
        return "<mdn.Clip " + std::to_string(c.clip.num_frames()) + " frames of " + c.clip.description().summary() + ">";
      });

  py::class_<PyStream>(m, "Stream", "A method run one frame at a time")
      .def("push", &PyStream::push, py::arg("frame"),
           "Push one frame (channels values, NaN: missing); returns the estimate of the frame pushed `lookahead` calls ago, or None")
      .def("flush", &PyStream::flush, "After the last push: the next frame still held back, or None")
      .def("reset", [](PyStream& s) { s.stream->reset(); })
      .def_property_readonly("lookahead", [](const PyStream& s) { return s.stream->lookahead(); })
      .def_property_readonly("channels", [](const PyStream& s) { return s.stream->channels(); });

  m.def("read", [](const std::string& path, const std::optional<std::string>& layout, std::optional<double> fps) {
    mdn::ClipReadOptions o;
    if (layout) o.keypoints.layout = *layout;
    if (fps) o.keypoints.fps = *fps;
    return mdn::read_clip(path, o);
  }, py::arg("path"), py::arg("layout") = py::none(), py::arg("fps") = py::none(),
        "Read a .bvh, AMASS .npz or keypoint file (.npy, .npz, .csv, an OpenPose folder)");
  m.def("read_bvh_text", [](const std::string& text, const std::string& name) { return mdn::read_clip_memory(text, "bvh", name); },
        py::arg("text"), py::arg("name") = "memory", "Read a BVH held in a string");
  m.def("write", [](const std::string& path, const mdn::ClipFile& c) { mdn::write_clip(c.clip, path, c.source.get()); },
        py::arg("path"), py::arg("clip"), "Write a clip by the path's extension (atomically)");
  m.def("methods", [] {
    py::list out;
    for (const auto& i : library().registry.all()) {
      py::dict d;
      d["name"] = i.name;
      d["family"] = i.family;
      d["description"] = i.description;
      d["parameters"] = i.parameters;
      d["available"] = library().registry.available(i.name);
      out.append(d);
    }
    return out;
  }, "Every method: name, family, description, parameters (key, default), available (its model is shipped)");
  m.def("models_dir", [] { return library().registry.models_dir(); },
        "The folder of the shipped models the methods load ($MDN_MODELS, else the installation's)");
  m.def("default_method", [](const mdn::ClipFile& c) { return mdn::choose_default_method(library().registry, c.clip).method; },
        py::arg("clip"), "The method `mdn denoise` uses on this clip when none is named");
  m.def("denoise", [](const mdn::ClipFile& c, const std::optional<std::string>& method, bool keep_root, bool keep_contacts,
                      bool fill_missing, const std::vector<std::string>& joints) {
    return denoise_clip(c, method, keep_root, keep_contacts, fill_missing, joints);
  }, py::arg("clip"), py::arg("method") = py::none(), py::arg("keep_root") = false, py::arg("keep_contacts") = false,
        py::arg("fill_missing") = false, py::arg("joints") = std::vector<std::string>{},
        "Denoise a clip as `mdn denoise` does; method None: the default for the clip");
  m.def("denoise", [](const py::array& raw, const std::optional<std::string>& method, double fps, const std::optional<std::string>& layout,
                      const mdn::ClipFile* skeleton, bool fill_missing, const std::vector<std::string>& joints,
                      std::optional<py::array_t<double>> out, const std::optional<py::array>& translations, bool keep_root,
                      bool keep_contacts) -> py::object {
    if (skeleton) {
      std::optional<Array> t;
      if (translations) t = Array::ensure(*translations);
      return denoise_rotations(Array::ensure(raw), *skeleton, method, fps, joints, t, keep_root, keep_contacts);
    }
    if (translations || keep_root) throw mdn::InputError("array", "translations= and keep_root= go with rotations on a skeleton (skeleton=)");
    require_shape(raw, 2, 3, "keypoints (frames, points, 2 or 3) or, with skeleton=, rotations (frames, joints, 4)");
    using Floats = py::array_t<float, py::array::c_style | py::array::forcecast>;
    if (!keep_contacts && raw.dtype().is(py::dtype::of<float>()) && (raw.flags() & py::array::c_style))
      return denoise_keypoints<float>(Floats::ensure(raw), method, fps, layout, fill_missing, std::move(out));
    const Array a = Array::ensure(raw);
    if (!a) throw mdn::InputError("array", "expected an array of numbers");
    return denoise_keypoints<double>(a, method, fps, layout, fill_missing, std::move(out), keep_contacts);
  }, py::arg("array"), py::arg("method") = py::none(), py::arg("fps") = 30.0, py::arg("layout") = py::none(),
        py::arg("skeleton") = nullptr, py::arg("fill_missing") = false, py::arg("joints") = std::vector<std::string>{},
        py::arg("out") = py::none(), py::arg("translations") = py::none(), py::arg("keep_root") = false, py::arg("keep_contacts") = false,
        "Denoise keypoints (frames, points, 2|3) in `layout` (into `out`, a float64 array of that shape, when given), or with "
        "skeleton= a clip, rotations (frames, joints, 4) of its joints; with translations= (frames, joints, 3) too (the root's "
        "position, the other joints' offsets, file units: clip.translations), the result is (rotations, translations). "
        "keep_contacts=True pins the feet (rotations, or 3D keypoints of a layout with legs) as `mdn denoise --keep-contacts`");
  m.def("stream", [](const std::string& method, std::optional<int> channels, double fps, const mdn::ClipFile* skeleton, bool translations,
                     bool keep_root, bool keep_contacts, std::optional<std::string> layout, int dims) {
    std::shared_ptr<const mdn::Method> meth = make_method(method);
    if (layout) {
      if (skeleton || translations || keep_root) throw mdn::InputError("stream", "layout= streams keypoints: skeleton=, translations= and keep_root= go with poses");
      if (dims != 2 && dims != 3) throw mdn::InputError("stream", "dims is " + std::to_string(dims) + ", not 2 or 3");
      auto s = std::make_unique<mdn::KeypointStream>(*meth, mdn::layout_named(*layout, dims, "layout"), mdn::check_fps(fps), "stream", keep_contacts);
      if (channels && *channels != s->channels())
        throw mdn::InputError("stream", "channels is " + std::to_string(*channels) + ", the layout's points have " + std::to_string(s->channels()));
      return PyStream{meth, std::move(s)};
    }
    if (skeleton) {
      if (skeleton->clip.kind() != mdn::ClipKind::Rotations) throw mdn::InputError("skeleton", "a keypoint clip, not rotations on a skeleton");
      mdn::PoseStreamOptions o;
      o.translations = translations;
      o.keep_root = keep_root;
      o.keep_contacts = keep_contacts;
      auto s = std::make_unique<mdn::RotationStream>(*meth, skeleton->clip.motion().shared_skeleton(), mdn::check_fps(fps), "stream", o);
      if (channels && *channels != s->channels())
        throw mdn::InputError("stream", "channels is " + std::to_string(*channels) + ", the skeleton's poses have " + std::to_string(s->channels()));
      return PyStream{meth, std::move(s)};
    }
    if (translations || keep_root || keep_contacts)
      throw mdn::InputError("stream", "translations=, keep_root= and keep_contacts= go with a stream of poses (skeleton=), keep_contacts= also with layout=");
    if (!channels) throw mdn::InputError("stream", "give channels (values per frame), or skeleton= a clip whose poses to stream");
    mdn::TrackInfo info;
    info.kind = mdn::TrackKind::Coordinates;
    info.fps = mdn::check_fps(fps);
    info.name = "stream";
    auto s = meth->open_stream(info, *channels);
    return PyStream{meth, std::move(s)};
  }, py::arg("method"), py::arg("channels") = py::none(), py::arg("fps") = 30.0, py::arg("skeleton") = nullptr,
        py::arg("translations") = false, py::arg("keep_root") = false, py::arg("keep_contacts") = false, py::arg("layout") = py::none(),
        py::arg("dims") = 3,
        "A stream of `channels` values per frame, or with skeleton= a clip, of its poses: every joint's local rotation, "
        "(joints * 4) values w, x, y, z per frame, as denoise(..., skeleton=) takes them, followed with translations=True by "
        "every joint's local translation (joints * 3 values), or with layout= (h36m-17, coco-17, ...) and dims= of that layout's "
        "keypoints (points * dims values, NaN: missing); keep_contacts=True pins the feet (poses, or 3D keypoints) as `mdn stream --keep-contacts`");
}
