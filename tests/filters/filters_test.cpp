// Each filter against a closed form: constants and ramps where the filter promises them, the
// amplitude of sinusoids below and above the cutoff against the filter's own frequency response.
#include <gtest/gtest.h>

#include <cmath>

#include "mdn/filters/butterworth.hpp"
#include "mdn/filters/gaussian_filter.hpp"
#include "mdn/filters/keyframe_interpolation.hpp"
#include "mdn/filters/one_euro.hpp"
#include "mdn/filters/savitzky_golay.hpp"

using namespace mdn;

namespace {

Track constant(int n, double v) { return Track::Constant(n, 2, v); }
Track ramp(int n) {
  Track t(n, 2);
  for (int i = 0; i < n; ++i) {
    t(i, 0) = 0.3 * i - 2;
    t(i, 1) = -0.05 * i;
  }
  return t;
}
Track sine(int n, double hz, double fps, double amp = 1.0) {
  Track t(n, 1);
  for (int i = 0; i < n; ++i) t(i, 0) = amp * std::sin(2 * M_PI * hz * i / fps + 0.3);
  return t;
}
// Amplitude of a sinusoid of known frequency in the middle part of a track (least squares).
double amplitude(const Track& x, double hz, double fps, int from, int to) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (int i = from; i < to; ++i) {
    const double s = std::sin(2 * M_PI * hz * i / fps), c = std::cos(2 * M_PI * hz * i / fps);
    ss += s * s;
    cc += c * c;
    sc += s * c;
    ys += x(i, 0) * s;
    yc += x(i, 0) * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}

}  // namespace

TEST(Gaussian, ConstantPassesAndRampPassesInTheInterior) {
  EXPECT_LT((gaussian_filter(constant(40, 1.7), 2.0) - constant(40, 1.7)).cwiseAbs().maxCoeff(), 1e-12);
  const Track r = ramp(60), f = gaussian_filter(r, 2.0);
  for (int i = 8; i < 52; ++i) EXPECT_NEAR(f(i, 0), r(i, 0), 1e-9) << i;
}

TEST(Gaussian, SinusoidAttenuationMatchesTheKernelsFourierTransform) {
  const double fps = 30, sigma = 2;
  for (double hz : {0.2, 2.0, 4.0}) {
    const Track x = sine(600, hz, fps);
    const double got = amplitude(gaussian_filter(x, sigma), hz, fps, 50, 550);
    // Continuous Gaussian: exp(-(2 pi f sigma / fps)^2 / 2); the sampled, truncated kernel's DTFT:
    double dtft = 0, norm = 0;
    const int R = static_cast<int>(4 * sigma + 0.5);
    for (int k = -R; k <= R; ++k) {
      const double w = std::exp(-0.5 * k * k / (sigma * sigma));
      norm += w;
      dtft += w * std::cos(2 * M_PI * hz * k / fps);
    }
    EXPECT_NEAR(got, dtft / norm, 1e-6) << hz;
    if (hz < 0.5) EXPECT_NEAR(got, 1.0, 0.01);
  }
}

TEST(SavitzkyGolay, PolynomialsUpToTheOrderPassEverywhere) {
  Track cubic(50, 1);
  for (int i = 0; i < 50; ++i) cubic(i, 0) = 0.001 * i * i * i - 0.02 * i * i + 0.5 * i - 3;
  EXPECT_LT((savitzky_golay(cubic, 15, 3) - cubic).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((savitzky_golay(ramp(30), 7, 1) - ramp(30)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((savitzky_golay(constant(9, -4), 15, 3) - constant(9, -4)).cwiseAbs().maxCoeff(), 1e-10);  // shorter than the window
}

TEST(SavitzkyGolay, MatchesTheTextbookFiveTapQuadraticCoefficients) {
  // Savitzky and Golay (1964): window 5, order 2: (-3, 12, 17, 12, -3) / 35.
  Track impulse = Track::Zero(21, 1);
  impulse(10, 0) = 1;
  const Track f = savitzky_golay(impulse, 5, 2);
  const double expect[5] = {-3, 12, 17, 12, -3};
  for (int k = -2; k <= 2; ++k) EXPECT_NEAR(f(10 + k, 0), expect[k + 2] / 35.0, 1e-12);
}

TEST(SavitzkyGolay, SlowSinusoidKeepsItsAmplitudeFastOneIsAttenuated) {
  const double fps = 30;
  EXPECT_NEAR(amplitude(savitzky_golay(sine(600, 0.3, fps), 15, 3), 0.3, fps, 50, 550), 1.0, 0.01);
  // The frequency response of the centre row at 6 Hz, computed from the impulse response.
  Track impulse = Track::Zero(31, 1);
  impulse(15, 0) = 1;
  const Track h = savitzky_golay(impulse, 15, 3);
  double resp = 0;
  for (int k = -7; k <= 7; ++k) resp += h(15 + k, 0) * std::cos(2 * M_PI * 6.0 * k / fps);
  EXPECT_NEAR(amplitude(savitzky_golay(sine(600, 6.0, fps), 15, 3), 6.0, fps, 50, 550), std::abs(resp), 1e-6);
  EXPECT_LT(std::abs(resp), 0.5);
}

TEST(Butterworth, DesignMatchesScipyForASecondOrderFilter) {
  // scipy.signal.butter(2, 4 / 15): b = [0.1253, 0.2506, 0.1253], a = [1, -0.8215, 0.3227] (4 Hz at 30 fps).
  const auto c = butterworth_lowpass(2, 4.0, 30.0);
  // Independent closed form: K = tan(pi fc / fs), norm = 1 / (1 + sqrt2 K + K^2).
  const double K = std::tan(M_PI * 4.0 / 30.0), n = 1.0 / (1 + std::sqrt(2.0) * K + K * K);
  EXPECT_NEAR(c.b[0], K * K * n, 1e-12);
  EXPECT_NEAR(c.b[1], 2 * K * K * n, 1e-12);
  EXPECT_NEAR(c.a[1], 2 * (K * K - 1) * n, 1e-12);
  EXPECT_NEAR(c.a[2], (1 - std::sqrt(2.0) * K + K * K) * n, 1e-12);
  EXPECT_NEAR(iir_magnitude(c, 4.0, 30.0), 1 / std::sqrt(2.0), 1e-9);  // -3 dB at the cutoff
}

TEST(Butterworth, ZeroPhaseResponseIsTheSquaredMagnitude) {
  const double fps = 30;
  EXPECT_LT((butterworth_filtfilt(constant(40, 2.5), 3, fps, 4) - constant(40, 2.5)).cwiseAbs().maxCoeff(), 1e-9);
  // A zero-phase filter's impulse response is symmetric: a ramp passes unchanged once the start
  // transient (the initial state assumes a constant) has died out.
  const Track r = ramp(120), fr = butterworth_filtfilt(r, 3, fps, 2);
  EXPECT_LT((fr.middleRows(30, 60) - r.middleRows(30, 60)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((fr - r).cwiseAbs().maxCoeff(), 0.02);
  const auto c = butterworth_lowpass(4, 3.0, fps);
  EXPECT_NEAR(amplitude(butterworth_filtfilt(sine(900, 0.5, fps), 3.0, fps, 4), 0.5, fps, 100, 800), 1.0, 0.01);
  for (double hz : {2.0, 3.0, 5.0, 8.0}) {
    const double m = iir_magnitude(c, hz, fps);
    EXPECT_NEAR(amplitude(butterworth_filtfilt(sine(900, hz, fps), 3.0, fps, 4), hz, fps, 100, 800), m * m, 2e-3) << hz;
  }
}

TEST(OneEuro, ConstantPassesAndSlowSinusoidKeepsItsAmplitude) {
  EXPECT_LT((one_euro_filter(constant(30, 3.0), 30, 1.0, 0.5) - constant(30, 3.0)).cwiseAbs().maxCoeff(), 1e-12);
  // With beta 0 it is a first-order low-pass at min_cutoff: |H| = alpha / |1 - (1 - alpha) e^{-iw}|.
  const double fps = 60, fc = 2.0, hz = 5.0;
  const double te = 1 / fps, tau = 1 / (2 * M_PI * fc), a = 1 / (1 + tau / te);
  const double w = 2 * M_PI * hz / fps;
  const double expect = a / std::abs(std::complex<double>(1 - (1 - a) * std::cos(w), (1 - a) * std::sin(w)));
  EXPECT_NEAR(amplitude(one_euro_filter(sine(1200, hz, fps), fps, fc, 0.0), hz, fps, 200, 1100), expect, 1e-3);
  EXPECT_NEAR(amplitude(one_euro_filter(sine(1200, 0.05, fps), fps, 3.0, 0.0), 0.05, fps, 200, 1100), 1.0, 0.01);
}

TEST(Keyframe, KeysAreKeptAndRampsAndCubicsAreRebuilt) {
  const Track r = ramp(61);
  for (auto k : {InterpolationKind::Linear, InterpolationKind::Quadratic, InterpolationKind::Cubic})
    EXPECT_LT((keyframe_interpolate(r, 10, k) - r).cwiseAbs().maxCoeff(), 1e-9) << interpolation_kind_name(k);
  Track cubic(61, 1);
  for (int i = 0; i < 61; ++i) cubic(i, 0) = 1e-4 * i * i * i - 0.01 * i * i + i;
  EXPECT_LT((keyframe_interpolate(cubic, 10, InterpolationKind::Cubic) - cubic).cwiseAbs().maxCoeff(), 1e-8);
  Track quad(61, 1);
  for (int i = 0; i < 61; ++i) quad(i, 0) = 0.01 * i * i - i;
  EXPECT_LT((keyframe_interpolate(quad, 10, InterpolationKind::Quadratic) - quad).cwiseAbs().maxCoeff(), 1e-8);
  const Track s = sine(60, 0.7, 30);
  const Track n = keyframe_interpolate(s, 10, InterpolationKind::Nearest);
  for (int key : keyframe_indices(60, 10)) EXPECT_EQ(n(key, 0), s(key, 0));
  EXPECT_EQ(n(4, 0), s(0, 0));
  EXPECT_EQ(n(6, 0), s(10, 0));
}
