// What the IB-DC coupling asks of the fluid each step: interpolate the velocity
// at every point, then spread a force from each, for a sparse set (the paper's
// sphere: 304 nodes on R = 3) and a dense one (a suspension, one point per node).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/fluid/fluid.hpp"

namespace {

using cytosol::Vec3;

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
    for (int k = 0; k < 64; ++k)  // one point in each node's cell, in node order
      for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) x.push_back(Vec3(i + unit(rng), j + unit(rng), k + unit(rng)));
  }
  std::vector<Vec3> u(x.size()), F(x.size(), Vec3(1e-6, 0, 0));
  fluid->step();
  for (auto _ : state) {
    fluid->interpolate_velocity(x, u);
    fluid->spread_force(x, F);
    benchmark::DoNotOptimize(u.data());
    state.PauseTiming();
    fluid->step();  // new populations: the streamed velocity must be computed again
    state.ResumeTiming();
  }
  state.counters["points/s"] =
      benchmark::Counter(double(x.size()), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_FluidPoints)
    ->ArgName("suspension")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
