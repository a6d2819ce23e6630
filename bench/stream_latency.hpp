// What the streaming latency benchmarks share: push a stream one frame at a time (noisy sines,
// one value per channel) and report the p50 and p99 of the pushes as counters (microseconds).
// `report_push_percentiles` is the reporting alone, for benchmarks that time their own pushes.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "mdn/denoise/method.hpp"

/// Sorts `micros` and sets the "p50_us" and "p99_us" counters from it (none when it is empty).
inline void report_push_percentiles(benchmark::State& state, std::vector<double>& micros) {
  std::sort(micros.begin(), micros.end());
  if (micros.empty()) return;
  state.counters["p50_us"] = micros[micros.size() / 2];
  state.counters["p99_us"] = micros[std::min(micros.size() - 1, micros.size() * 99 / 100)];
}

inline void measure_pushes(benchmark::State& state, mdn::Stream& stream, int channels, double amplitude) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 0.05);
  std::vector<double> frame(channels), out(channels);
  std::vector<double> micros;
  long t = 0;
  for (auto _ : state) {
    for (int c = 0; c < channels; ++c) frame[c] = amplitude * std::sin(0.05 * t + c) + n(rng);
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(stream.push(frame.data(), out.data()));
    micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    ++t;
  }
  report_push_percentiles(state, micros);
}
