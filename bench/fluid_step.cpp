// One lattice step (fused stream-collide with forcing) against the memory
// roofline: MLUPS, effective GB/s at 19 populations read and written per node
// (304 B in double, 152 in float), and that as a fraction of STREAM triad
// measured in the same process. The populations are all the sweep moves in an
// unforced box: the fields are computed when read (lb_fields.cpp).
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench/roofline.hpp"
#include "solver/fluid/fluid.hpp"

namespace {

using cytosol::FluidParams;
using cytosol::Precision;

void BM_FluidStep(benchmark::State& state) {
  FluidParams p;
  p.n = {static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
         static_cast<int>(state.range(2))};
  p.precision = state.range(3) == 64 ? Precision::f64 : Precision::f32;
  p.walls[2].present = state.range(4) != 0;
  auto fluid = cytosol::make_fluid(p);
  fluid->set_body_force({1e-6, 0, 0});
  const double roofline_gbs = cytosol::bench::stream_triad_gbs();
  for (int warm = 0; warm < 2; ++warm) fluid->step();

  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) fluid->step();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;

  const double updates = double(fluid->nodes()) * state.iterations();
  const double gbs = updates * 19 * 2 * (state.range(3) / 8) * 1e-9 / elapsed.count();
  state.counters["MLUPS"] = updates * 1e-6 / elapsed.count();
  state.counters["GB/s"] = gbs;
  state.counters["roofline"] = gbs / roofline_gbs;
}

// Arguments: nodes along x, y, z, storage bits, walls on z. 128 x 8 x 8 (1.7 MB in
// double) fits in the last-level cache with rows as long as the 128^3 box's: its
// rate is the kernel's ceiling without the memory, to tell a compute-bound sweep
// from a bandwidth-bound one. 24^3 is in cache too, but its short rows add the
// per-row setup (run_links) that small case boxes pay.
BENCHMARK(BM_FluidStep)
    ->ArgNames({"nx", "ny", "nz", "bits", "zwalls"})
    ->Args({24, 24, 24, 64, 0})
    ->Args({128, 8, 8, 64, 0})
    ->Args({64, 64, 64, 64, 0})
    ->Args({128, 128, 128, 64, 0})
    ->Args({128, 128, 128, 64, 1})
    ->Args({128, 8, 8, 32, 0})
    ->Args({64, 64, 64, 32, 0})
    ->Args({128, 128, 128, 32, 0})
    ->Args({128, 128, 128, 32, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
