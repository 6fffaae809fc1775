// One lattice step (fused stream-collide, forcing, fields) against the memory
// roofline: MLUPS, effective GB/s at 19 populations read and written per node
// (304 B in double, 152 in float), and that as a fraction of STREAM triad
// measured in the same process.
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench/roofline.hpp"
#include "solver/fluid/fluid.hpp"

namespace {

using cytosol::FluidParams;
using cytosol::Precision;

void BM_FluidStep(benchmark::State& state) {
  FluidParams p;
  const int n = static_cast<int>(state.range(0));
  p.n = {n, n, n};
  p.precision = state.range(1) == 64 ? Precision::f64 : Precision::f32;
  p.walls[2].present = state.range(2) != 0;
  auto fluid = cytosol::make_fluid(p);
  fluid->set_body_force({1e-6, 0, 0});
  const double roofline_gbs = cytosol::bench::stream_triad_gbs();
  for (int warm = 0; warm < 2; ++warm) fluid->step();

  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) fluid->step();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;

  const double updates = double(fluid->nodes()) * state.iterations();
  const double gbs = updates * 19 * 2 * (state.range(1) / 8) * 1e-9 / elapsed.count();
  state.counters["MLUPS"] = updates * 1e-6 / elapsed.count();
  state.counters["GB/s"] = gbs;
  state.counters["roofline"] = gbs / roofline_gbs;
}

// Arguments: nodes per axis, storage bits, walls on z. 24^3 (2 MB in double)
// fits in the last-level cache: its rate is the kernel's ceiling without the
// memory, to tell a compute-bound sweep from a bandwidth-bound one.
BENCHMARK(BM_FluidStep)
    ->ArgNames({"n", "bits", "zwalls"})
    ->Args({24, 64, 0})
    ->Args({64, 64, 0})
    ->Args({128, 64, 0})
    ->Args({128, 64, 1})
    ->Args({64, 32, 0})
    ->Args({128, 32, 0})
    ->Args({128, 32, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
