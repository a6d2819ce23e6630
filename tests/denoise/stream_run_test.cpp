// The streaming harness (denoise/stream_run.hpp): it feeds one frame at a time, so a method can
// use no frame beyond t + lookahead; a stream that holds frames back longer than it declares is
// refused, naming it; a method's offline run (which may peek) is never used.
#include <gtest/gtest.h>

#include <deque>

#include "mdn/denoise/registry.hpp"
#include "mdn/denoise/stream_run.hpp"
#include "mdn/io/input_error.hpp"

using namespace mdn;

namespace {

// Declares `declared` frames of lookahead; its stream hands frame t out after frame t + `actual`
// (the mean of frames t .. t + actual); its offline run averages t .. t + 3, peeking further.
class DelayMethod : public Method {
 public:
  DelayMethod(int declared, int actual) : actual_(actual) { req_.lookahead = declared; req_.any_channels = true; }
  std::string name() const override { return "delay"; }
  const MethodRequirements& requirements() const override { return req_; }

 protected:
  void run(const TrackView& in, TrackSpan out, const TrackInfo&) const override {
    for (Eigen::Index t = 0; t < in.rows(); ++t) {
      const Eigen::Index e = std::min<Eigen::Index>(t + 3, in.rows() - 1);
      out.row(t) = in.middleRows(t, e - t + 1).colwise().mean();
    }
  }
  std::unique_ptr<Stream> make_stream(const TrackInfo&, int channels) const override {
    struct S : Stream {
      int lag, reported, c;
      std::deque<std::vector<double>> held;
      S(int l, int r, int ch) : lag(l), reported(r), c(ch) {}
      int channels() const override { return c; }
      int lookahead() const override { return reported; }  // what it claims, whatever it does
      void mean_out(double* out) const {
        for (int k = 0; k < c; ++k) {
          double s = 0;
          for (const auto& f : held) s += f[k];
          out[k] = s / held.size();
        }
      }
      bool push(const double* in, double* out) override {
        held.emplace_back(in, in + c);
        if (static_cast<int>(held.size()) <= lag) return false;
        mean_out(out);
        held.pop_front();
        return true;
      }
      bool flush(double* out) override {
        if (held.empty()) return false;
        mean_out(out);
        held.pop_front();
        return true;
      }
      void reset() override { held.clear(); }
    };
    return std::make_unique<S>(actual_, req_.lookahead, channels);
  }

 private:
  int actual_;
  MethodRequirements req_;
};

Track ramp(int frames) {
  Track x(frames, 2);
  for (int t = 0; t < frames; ++t) x(t, 0) = t * t, x(t, 1) = -t;
  return x;
}

TrackInfo coordinates() {
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  info.name = "window";
  return info;
}

}  // namespace

TEST(StreamRun, UsesTheStreamNeverTheOfflineRun) {
  const DelayMethod honest(2, 2);
  const Track x = ramp(12);
  const Track streamed = run_as_stream(honest, view_of(x), coordinates());
  const Track offline = honest.denoise(x, coordinates());
  EXPECT_DOUBLE_EQ(streamed(0, 0), (0 + 1 + 4) / 3.0) << "frame 0 from frames 0..2 only";
  EXPECT_NE(streamed(0, 0), offline(0, 0)) << "the offline run peeks at frame 3";
  EXPECT_DOUBLE_EQ(streamed(11, 0), 121) << "the last frame from itself";
}

TEST(StreamRun, RefusesAStreamThatHoldsFramesLongerThanItDeclares) {
  const DelayMethod peeking(0, 2);
  const Track x = ramp(10);
  try {
    run_as_stream(peeking, view_of(x), coordinates());
    FAIL() << "a stream that declares lookahead 0 but uses two later frames must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("window: delay declares a lookahead of 0 frames but frame 0"), std::string::npos) << e.what();
  }
  const DelayMethod early(3, 1);
  try {
    run_as_stream(early, view_of(x), coordinates());
    FAIL() << "a stream that hands frames out before its declared lookahead breaks the contract";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("before its lookahead of 3 frames"), std::string::npos) << e.what();
  }
}

TEST(StreamRun, RefusesMethodsThatDoNotStreamAndMatchesTheOfflineRunOfHonestOnes) {
  MethodRegistry reg;
  register_classical_methods(reg);
  const Track x = ramp(40);
  EXPECT_THROW(run_as_stream(*reg.make("gaussian"), view_of(x), coordinates()), InputError);
  for (const char* spec : {"one-euro", "kalman:lookahead=2", "savgol-online:window=9:lookahead=4", "butterworth-online"}) {
    const auto m = reg.make(spec);
    const Track a = run_as_stream(*m, view_of(x), coordinates());
    const Track b = m->denoise(x, coordinates());
    EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0) << spec;
  }
}
