// The classical methods: identity ("noisy"), keyframe interpolation, Gaussian,
// Savitzky-Golay, Butterworth, One-Euro, the Kalman filter (and its fixed-lag smoother) and the Laplacian-L1 objective (paper's Adam procedure
// and the exact solver). Default parameters are the ones chosen on the validation split under the
// paper protocol (30 fps; docs/results.md); laplacian-adam keeps the paper's own values. Body tracks are continuous axis-angle, so any filtered value is a valid
// rotation; root tracks go through the same filter (denoise/clip_denoise.hpp). One-Euro is a
// stream (causal, no lookahead), the Kalman filter one with `lookahead` frames; the offline run of
// each is its stream over the track.
#include <fmt/format.h>

#include "mdn/denoise/registry.hpp"
#include "mdn/filters/butterworth.hpp"
#include "mdn/filters/causal_savgol.hpp"
#include "mdn/filters/gaussian_filter.hpp"
#include "mdn/filters/kalman.hpp"
#include "mdn/filters/keyframe_interpolation.hpp"
#include "mdn/filters/laplacian_l1.hpp"
#include "mdn/filters/one_euro.hpp"
#include "mdn/filters/savitzky_golay.hpp"

namespace mdn {

namespace {

// A per-channel filter of any track, offline.
class TrackMethod : public Method {
 public:
  TrackMethod(std::string name, std::function<Track(const Track&, double)> f, MethodRequirements req = {})
      : name_(std::move(name)), f_(std::move(f)), req_(std::move(req)) {}
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  void run(const TrackView& in, TrackSpan out, const TrackInfo& info) const override { out = f_(Track(in), info.fps); }
  Track run_track(const Track& in, const TrackInfo& info) const override { return f_(in, info.fps); }

 private:
  std::string name_;
  std::function<Track(const Track&, double)> f_;
  MethodRequirements req_;
};

// One-Euro as a stream: one OneEuroState per stream, no lookahead.
class OneEuroStream : public Stream {
 public:
  OneEuroStream(int channels, double fps, double mc, double b, double dc) : state_(channels, fps, mc, b, dc) {}
  int channels() const override { return state_.channels(); }
  int lookahead() const override { return 0; }
  bool push(const double* in, double* out) override {
    state_.push(in, out);
    return true;
  }
  bool flush(double*) override { return false; }
  void reset() override { state_.reset(); }

 private:
  OneEuroState state_;
};

class OneEuroMethod : public Method {
 public:
  OneEuroMethod(std::string name, double mc, double b, double dc) : name_(std::move(name)), mc_(mc), b_(b), dc_(dc) { req_.lookahead = 0; }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  std::unique_ptr<Stream> make_stream(const TrackInfo& info, int channels) const override {
    return std::make_unique<OneEuroStream>(channels, info.fps, mc_, b_, dc_);
  }

 private:
  std::string name_;
  double mc_, b_, dc_;
  MethodRequirements req_;
};

// A filter state with a lookahead (push, flush, reset: filters/kalman.hpp, causal_savgol.hpp) as a stream.
template <typename State>
class StateStream : public Stream {
 public:
  explicit StateStream(State state) : state_(std::move(state)) {}
  int channels() const override { return state_.channels(); }
  int lookahead() const override { return state_.lookahead(); }
  bool push(const double* in, double* out) override { return state_.push(in, out); }
  bool flush(double* out) override { return state_.flush(out); }
  void reset() override { state_.reset(); }

 private:
  State state_;
};

// A streaming method whose streams `make` builds from the frame rate and the channel count.
class StreamingMethod : public Method {
 public:
  using Make = std::function<std::unique_ptr<Stream>(double fps, int channels)>;
  StreamingMethod(std::string name, int lookahead, Make make) : name_(std::move(name)), make_(std::move(make)) { req_.lookahead = lookahead; }
  void set_min_fps(double fps, std::string reason) {
    req_.min_fps = fps;
    req_.min_fps_reason = std::move(reason);
  }
  std::string name() const override { return name_; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  std::unique_ptr<Stream> make_stream(const TrackInfo& info, int channels) const override { return make_(info.fps, channels); }

 private:
  std::string name_;
  Make make_;
  MethodRequirements req_;
};

int lookahead_of(const MethodSpec& s, int most) {
  const int l = s.integer("lookahead", 0);
  if (l < 0 || l > most) throw std::invalid_argument("method '" + s.name + "': lookahead must be in 0.." + std::to_string(most) + " frames");
  return l;
}

std::string param_text(const MethodSpec& s, const std::vector<std::pair<std::string, std::string>>& defaults) {
  std::string t;
  for (const auto& [k, d] : defaults) t += ":" + k + "=" + s.string(k, d);
  return t;
}

double positive(const MethodSpec& s, const std::string& k, double d) {
  const double v = s.number(k, d);
  if (!(v > 0)) throw std::invalid_argument("method '" + s.name + "': " + k + " must be positive");
  return v;
}

}  // namespace

void register_classical_methods(MethodRegistry& r) {
  r.add({"noisy", "reference", "The input unchanged (the row every method is compared with)", {}, {},
         [](const MethodSpec&, const MethodContext&, const ModelStore&) {
           return std::make_unique<TrackMethod>("noisy", [](const Track& x, double) { return x; });
         }});
  for (const std::string kind : {"nearest", "linear", "quadratic", "cubic"}) {
    const std::vector<std::pair<std::string, std::string>> p = {{"step", "10"}};
    r.add({"keyframe-" + kind, "classical", "Keep 1 frame in `step` and rebuild by " + kind + " interpolation (paper 4.1, pose space)", p, {},
           [kind, p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const int step = s.integer("step", 10);
             if (step < 1) throw std::invalid_argument("method '" + s.name + "': step must be at least 1");
             const auto k = parse_interpolation_kind(kind);
             return std::make_unique<TrackMethod>("keyframe-" + kind + param_text(s, p),
                                                  [step, k](const Track& x, double) { return keyframe_interpolate(x, step, k); });
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"sigma", "1.75"}};
    r.add({"gaussian", "classical", "Gaussian smoothing, sigma in frames", p,
           {"sigma=0.75", "sigma=1", "sigma=1.25", "sigma=1.5", "sigma=1.75", "sigma=2", "sigma=2.25", "sigma=2.5", "sigma=3", "sigma=4"},
           [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const double sigma = positive(s, "sigma", 1.75);
             return std::make_unique<TrackMethod>("gaussian" + param_text(s, p), [sigma](const Track& x, double) { return gaussian_filter(x, sigma); });
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"window", "13"}, {"order", "3"}};
    std::vector<std::string> grid;
    for (int o : {2, 3, 4, 5})
      for (int w = 5; w <= 31; w += 2)
        if (w > o + 1) grid.push_back(fmt::format("window={}:order={}", w, o));
    r.add({"savgol", "classical", "Savitzky-Golay: least-squares polynomial of `order` over `window` frames", p, grid,
           [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const int w = s.integer("window", 13), o = s.integer("order", 3);
             if (w < 1 || w % 2 == 0 || o < 0 || o >= w) throw std::invalid_argument("method 'savgol': window must be odd and above order");
             return std::make_unique<TrackMethod>("savgol" + param_text(s, p), [w, o](const Track& x, double) { return savitzky_golay(x, w, o); });
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"cutoff", "3"}, {"order", "2"}};
    std::vector<std::string> grid;
    for (int o : {1, 2, 4})
      for (double c : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0}) grid.push_back(fmt::format("cutoff={:g}:order={}", c, o));
    r.add({"butterworth", "classical", "Zero-phase Butterworth low-pass (forward-backward), cutoff in Hz", p, grid,
           [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const double c = positive(s, "cutoff", 3);
             const int o = s.integer("order", 2);
             if (o < 1 || o > 12) throw std::invalid_argument("method 'butterworth': order must be in 1..12");
             MethodRequirements req;
             req.min_fps = 2 * c;
             req.min_fps_reason = fmt::format("butterworth: cutoff {:g} Hz is not below the Nyquist rate (half the frame rate)", c);
             return std::make_unique<TrackMethod>(
                 "butterworth" + param_text(s, p), [c, o](const Track& x, double fps) { return butterworth_filtfilt(x, c, fps, o); }, req);
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"min_cutoff", "3"}, {"beta", "1"}, {"d_cutoff", "1"}};
    std::vector<std::string> grid;
    for (double mc : {0.5, 1.0, 1.5, 2.0, 3.0, 5.0})
      for (double b : {0.0, 0.05, 0.1, 0.3, 0.5, 1.0}) grid.push_back(fmt::format("min_cutoff={:g}:beta={:g}", mc, b));
    r.add({"one-euro", "classical", "One-Euro filter (causal, speed-adaptive), cutoffs in Hz", p, grid,
           [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const double mc = positive(s, "min_cutoff", 3), b = s.number("beta", 1), dc = positive(s, "d_cutoff", 1);
             if (b < 0) throw std::invalid_argument("method 'one-euro': beta must be non-negative");
             return std::make_unique<OneEuroMethod>("one-euro" + param_text(s, p), mc, b, dc);
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"model", "cv"}, {"q", "3000"}, {"lookahead", "0"}};
    std::vector<std::string> grid;
    for (double q : {100.0, 300.0, 1000.0, 3000.0, 10000.0, 30000.0, 1e5}) grid.push_back(fmt::format("model=cv:q={:g}", q));
    for (double q : {1e4, 1e5, 1e6, 1e7, 1e8}) grid.push_back(fmt::format("model=ca:q={:g}", q));
    r.add({"kalman", "classical",
           "Kalman filter, constant velocity (cv) or acceleration (ca), q the process noise per unit measurement noise; "
           "lookahead > 0: its fixed-lag smoother (frame t from the frames up to t + lookahead)",
           p, grid, [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const std::string model = s.string("model", "cv");
             if (model != "cv" && model != "ca") throw std::invalid_argument("method 'kalman': model must be cv or ca");
             const double q = positive(s, "q", 3000);
             const int lookahead = lookahead_of(s, 120);
             const KalmanModel m = model == "cv" ? KalmanModel::ConstantVelocity : KalmanModel::ConstantAcceleration;
             return std::make_unique<StreamingMethod>("kalman" + param_text(s, p), lookahead, [m, q, lookahead](double fps, int channels) {
               return std::make_unique<StateStream<KalmanLagState>>(KalmanLagState(channels, fps, m, q, lookahead));
             });
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"cutoff", "3"}, {"order", "2"}};
    std::vector<std::string> grid;
    for (int o : {1, 2, 3})
      for (double c : {1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0}) grid.push_back(fmt::format("cutoff={:g}:order={}", c, o));
    r.add({"butterworth-online", "classical", "Butterworth low-pass run forward only (causal), cutoff in Hz", p, grid,
           [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const double c = positive(s, "cutoff", 3);
             const int o = s.integer("order", 2);
             if (o < 1 || o > 12) throw std::invalid_argument("method 'butterworth-online': order must be in 1..12");
             auto m = std::make_unique<StreamingMethod>("butterworth-online" + param_text(s, p), 0, [c, o](double fps, int channels) {
               return std::make_unique<StateStream<IirStreamState>>(IirStreamState(channels, butterworth_lowpass(o, c, fps)));
             });
             m->set_min_fps(2 * c, fmt::format("butterworth-online: cutoff {:g} Hz is not below the Nyquist rate (half the frame rate)", c));
             return m;
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"window", "13"}, {"order", "2"}, {"lookahead", "0"}};
    std::vector<std::string> grid;
    for (int o : {1, 2, 3})
      for (int w : {5, 7, 9, 13, 17, 21, 25})
        if (w > o + 1) grid.push_back(fmt::format("window={}:order={}", w, o));
    r.add({"savgol-online", "classical",
           "Savitzky-Golay over the `window` frames that end `lookahead` frames after the one estimated (0: causal)", p, grid,
           [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const int w = s.integer("window", 13), o = s.integer("order", 2);
             if (w < 1 || o < 0 || o >= w) throw std::invalid_argument("method 'savgol-online': window must be above order");
             const int lookahead = lookahead_of(s, w - 1);
             return std::make_unique<StreamingMethod>("savgol-online" + param_text(s, p), lookahead, [w, o, lookahead](double, int channels) {
               return std::make_unique<StateStream<CausalSavgolState>>(CausalSavgolState(channels, w, o, lookahead));
             });
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"lambda", "0.1"}, {"iterations", "10000"}, {"lr", "0.05"}};
    r.add({"laplacian-adam", "classical", "min ||x-y||^2 + lambda ||Lap x||_1 by the paper's Adam procedure (4.2)", p, {},
           [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const double l = s.number("lambda", 0.1), lr = positive(s, "lr", 0.05);
             const int it = s.integer("iterations", 10000);
             if (l < 0 || it < 1) throw std::invalid_argument("method 'laplacian-adam': lambda >= 0 and iterations >= 1");
             return std::make_unique<TrackMethod>("laplacian-adam" + param_text(s, p),
                                                  [l, it, lr](const Track& x, double) { return laplacian_l1_adam(x, l, it, lr).x; });
           }});
  }
  {
    const std::vector<std::pair<std::string, std::string>> p = {{"lambda", "0.5"}};
    r.add({"laplacian", "classical", "min ||x-y||^2 + lambda ||Lap x||_1 solved exactly (interior point + active-set polish)", p,
           // lambda is in the track's unit (radians for rotations, mm or pixels for keypoints): the
           // grid spans both.
           {"lambda=0.03", "lambda=0.1", "lambda=0.2", "lambda=0.3", "lambda=0.5", "lambda=1", "lambda=2", "lambda=4", "lambda=8", "lambda=16",
            "lambda=32", "lambda=64", "lambda=128", "lambda=256"},
           [p](const MethodSpec& s, const MethodContext&, const ModelStore&) {
             const double l = s.number("lambda", 0.5);
             if (l < 0) throw std::invalid_argument("method 'laplacian': lambda must be non-negative");
             return std::make_unique<TrackMethod>("laplacian" + param_text(s, p), [l](const Track& x, double) { return laplacian_l1_exact(x, l).x; });
           }});
  }
}

}  // namespace mdn
