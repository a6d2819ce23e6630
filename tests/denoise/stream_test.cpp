// Streams (denoise/method.hpp): One-Euro pushed frame by frame gives exactly its offline result,
// streams opened from one configured method keep their own state, reset starts over, and a missing
// frame holds the last estimate then resumes over the elapsed time (One-Euro's timestamps).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mdn/denoise/registry.hpp"
#include "mdn/filters/one_euro.hpp"
#include "mdn/io/input_error.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

Track jittery(int frames, int channels, unsigned seed) {
  std::srand(seed);
  Track x(frames, channels);
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < channels; ++c) x(t, c) = std::sin(0.05 * t * (c + 1) + c) + 0.05 * (std::rand() / double(RAND_MAX) - 0.5);
  return x;
}

// The textbook One-Euro filter (Casiez et al. 2012, the authors' reference code) on one channel,
// with timestamps: written here independently of filters/one_euro.cpp.
double alpha(double dt, double cutoff) { return 1.0 / (1.0 + 1.0 / (2 * M_PI * cutoff) / dt); }
std::vector<double> reference_one_euro(const std::vector<double>& x, const std::vector<double>& t, double mc, double beta, double dc) {
  std::vector<double> y(x.size());
  double xh = x[0], dxh = 0;
  y[0] = x[0];
  for (size_t i = 1; i < x.size(); ++i) {
    const double dt = t[i] - t[i - 1];
    const double dx = (x[i] - xh) / dt;
    dxh = alpha(dt, dc) * dx + (1 - alpha(dt, dc)) * dxh;
    const double a = alpha(dt, mc + beta * std::abs(dxh));
    xh = a * x[i] + (1 - a) * xh;
    y[i] = xh;
  }
  return y;
}

}  // namespace

TEST(OneEuroStream, FrameByFrameEqualsTheOfflineRunExactly) {
  const MethodRegistry reg = test::classical_registry();
  const auto method = reg.make("one-euro:min_cutoff=1.5:beta=0.3");
  ASSERT_EQ(method->requirements().lookahead, 0);
  const Track x = jittery(200, 5, 1);
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  info.fps = 60;
  const Track offline = method->denoise(x, info);
  EXPECT_EQ(offline, one_euro_filter(x, 60, 1.5, 0.3));
  auto s = method->open_stream(info, 5);
  EXPECT_EQ(s->lookahead(), 0);
  EXPECT_EQ(s->channels(), 5);
  for (int t = 0; t < x.rows(); ++t) {
    Eigen::RowVectorXd in = x.row(t), out(5);
    ASSERT_TRUE(s->push(in.data(), out.data())) << t;
    for (int c = 0; c < 5; ++c) ASSERT_EQ(out[c], offline(t, c)) << t << " " << c;
  }
  double dummy[5];
  EXPECT_FALSE(s->flush(dummy));
  // Against the authors' formulation, written independently above.
  std::vector<double> xs(200), ts(200);
  for (int t = 0; t < 200; ++t) xs[t] = x(t, 2), ts[t] = t / 60.0;
  const auto ref = reference_one_euro(xs, ts, 1.5, 0.3, 1.0);
  for (int t = 0; t < 200; ++t) EXPECT_NEAR(offline(t, 2), ref[t], 1e-12) << t;
}

TEST(OneEuroStream, TwoStreamsOfOneMethodInterleavedEachEqualTheirOwnOfflineRun) {
  const MethodRegistry reg = test::classical_registry();
  const auto method = reg.make("one-euro");
  TrackInfo info;
  info.kind = TrackKind::Coordinates;
  info.fps = 30;
  const Track a = jittery(120, 3, 2), b = jittery(90, 3, 3) * 4.0;
  const Track ra = method->denoise(a, info), rb = method->denoise(b, info);
  auto sa = method->open_stream(info, 3), sb = method->open_stream(info, 3);
  Track oa(a.rows(), 3), ob(b.rows(), 3);
  for (int t = 0; t < a.rows(); ++t) {
    Eigen::RowVectorXd in = a.row(t), out(3);
    sa->push(in.data(), out.data());
    oa.row(t) = out;
    if (t < b.rows()) {
      in = b.row(t);
      sb->push(in.data(), out.data());
      ob.row(t) = out;
    }
  }
  EXPECT_EQ(oa, ra);
  EXPECT_EQ(ob, rb);
  // Reset: the stream starts over as if new.
  sa->reset();
  for (int t = 0; t < b.rows(); ++t) {
    Eigen::RowVectorXd in = b.row(t), out(3);
    sa->push(in.data(), out.data());
    ASSERT_EQ(Track(out), Track(rb.row(t))) << t;
  }
}

TEST(OneEuroStream, AMissingFrameHoldsTheEstimateAndTheNextUsesTheElapsedTime) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  OneEuroState s(1, 30, 2.0, 0.5, 1.0);
  std::vector<double> x = {0.0, 0.2, 0.35, nan, nan, 0.9, 1.0}, y(x.size());
  for (size_t i = 0; i < x.size(); ++i) s.push(&x[i], &y[i]);
  EXPECT_EQ(y[3], y[2]);
  EXPECT_EQ(y[4], y[2]);
  // Frames 3 and 4 were missing: frame 5 is filtered over 3 frames of time, as the reference
  // filter with timestamps does on the frames that exist.
  const auto ref = reference_one_euro({0.0, 0.2, 0.35, 0.9, 1.0}, {0, 1 / 30.0, 2 / 30.0, 5 / 30.0, 6 / 30.0}, 2.0, 0.5, 1.0);
  EXPECT_NEAR(y[5], ref[3], 1e-12);
  EXPECT_NEAR(y[6], ref[4], 1e-12);
  // Nothing seen yet: nothing to give.
  OneEuroState fresh(1, 30, 2.0, 0.5);
  double out = 0;
  fresh.push(&nan, &out);
  EXPECT_TRUE(std::isnan(out));
}

TEST(Streams, AMethodThatNeedsTheWholeClipRefusesToStream) {
  const MethodRegistry reg = test::classical_registry();
  TrackInfo info;
  info.name = "live";
  EXPECT_FALSE(reg.make("gaussian")->requirements().streams());
  try {
    reg.make("gaussian")->open_stream(info, 3);
    FAIL() << "gaussian opened a stream";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("live: gaussian:sigma=1.75 does not stream"), std::string::npos) << e.what();
  }
}
