// What the IB-DC coupling asks of the fluid each step, phase by phase: locate the
// points' stencils, interpolate the velocity at every point, spread a force from
// each; for a sparse set (the paper's sphere: 304 nodes on R = 3) and a dense one
// (a suspension, one point per node, in random order). Timing the phases apart
// shows which one limits the coupling.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/fluid/fluid.hpp"

namespace {

using cytosol::Vec3;

enum Phase { locate, interpolate, spread };

void BM_FluidPoints(benchmark::State& state) {
  cytosol::FluidParams p;
  p.n = {64, 64, 64};
  p.walls[2].present = true;
  auto fluid = cytosol::make_fluid(p);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool sphere = state.range(0) == 0;
  std::vector<Vec3> x;
  if (sphere) {
    for (int i = 0; i < 304; ++i) {  // a random point set on the sphere
      const double cos_t = 2 * unit(rng) - 1, phi = 2 * M_PI * unit(rng);
      const double sin_t = std::sqrt(1 - cos_t * cos_t);
      x.push_back(Vec3::Constant(32.0) +
                  3.0 * Vec3(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t));
    }
  } else {
    for (int i = 0; i < 64 * 64 * 64; ++i)
      x.push_back(64.0 * Vec3(unit(rng), unit(rng), unit(rng)));
  }
  std::vector<Vec3> u(x.size()), F(x.size(), Vec3(1e-6, 0, 0));
  cytosol::PointStencils at;
  fluid->locate(x, at);
  const auto phase = static_cast<Phase>(state.range(1));
  for (auto _ : state) {
    if (phase == locate) fluid->locate(x, at);
    if (phase == interpolate) fluid->interpolate_velocity(at, u);
    if (phase == spread) fluid->spread_force(at, F);
    benchmark::DoNotOptimize(u.data());
    if (phase == interpolate && !sphere) {
      state.PauseTiming();
      fluid->step();  // new populations: the lattice-wide streamed velocity is recomputed
      state.ResumeTiming();
    }
  }
  state.SetLabel(phase == locate ? "locate" : phase == interpolate ? "interpolate" : "spread");
  state.counters["points/s"] =
      benchmark::Counter(double(x.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = omp_get_max_threads();
}

BENCHMARK(BM_FluidPoints)
    ->ArgNames({"suspension", "phase"})
    ->ArgsProduct({{0, 1}, {locate, interpolate, spread}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
