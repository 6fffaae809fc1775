// Memory-bandwidth benchmarks (STREAM copy and triad) that every bench_* binary
// carries, so a kernel's GB/s is quoted against the bandwidth of the same run.
#include "bench/roofline.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>

namespace cytosol::bench {
namespace {

// Three arrays of 2^25 doubles: 768 MiB in all, far beyond any cache.
constexpr std::int64_t elements = std::int64_t{1} << 25;

struct Arrays {
  std::unique_ptr<double[]> a{new double[elements]}, b{new double[elements]},
      c{new double[elements]};
  Arrays() {
    // First touch with the schedule of the sweeps.
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < elements; ++i) a[i] = 0.0, b[i] = 1.0, c[i] = 2.0;
  }
  void copy() {
    double* __restrict out = a.get();
    const double* __restrict in = b.get();
#pragma omp parallel for simd schedule(static)
    for (std::int64_t i = 0; i < elements; ++i) out[i] = in[i];
  }
  void triad(double s) {
    double* __restrict out = a.get();
    const double* __restrict x = b.get(), * __restrict y = c.get();
#pragma omp parallel for simd schedule(static)
    for (std::int64_t i = 0; i < elements; ++i) out[i] = x[i] + s * y[i];
  }
};

Arrays& arrays() {
  static Arrays instance;
  return instance;
}

void report(benchmark::State& state, int arrays_moved) {
  const double bytes = double(arrays_moved) * sizeof(double) * elements;
  state.counters["GB/s"] =
      benchmark::Counter(bytes * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = omp_get_max_threads();
}

void BM_StreamCopy(benchmark::State& state) {
  arrays();  // allocated and first touched outside the timing
  for (auto _ : state) {
    arrays().copy();
    benchmark::ClobberMemory();
  }
  report(state, 2);
}

void BM_StreamTriad(benchmark::State& state) {
  arrays();  // allocated and first touched outside the timing
  for (auto _ : state) {
    arrays().triad(3.0);
    benchmark::ClobberMemory();
  }
  report(state, 3);
}

BENCHMARK(BM_StreamCopy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StreamTriad)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

double stream_triad_gbs() {
  static const double gbs = [] {
    double best = 0.0;
    for (int sweep = 0; sweep < 5; ++sweep) {
      const auto t0 = std::chrono::steady_clock::now();
      arrays().triad(3.0);
      const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
      best = std::max(best, 3.0 * sizeof(double) * elements * 1e-9 / dt.count());
    }
    return best;
  }();
  return gbs;
}

}  // namespace cytosol::bench
