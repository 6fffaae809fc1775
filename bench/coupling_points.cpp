// The IB-DC coupling effect per step (locate each point's stencil, interpolate the
// streamed velocity, apply the friction, spread the reaction), per point, for the
// two kinds of point sets the cases couple: 1 to 1000 RBCs of 1002 nodes on a
// 10 um grid, and DP suspensions at phi = 0.5, r_h = 0.5 um (about one DP per
// lattice node) of 1e4 to 1e6 points, exchanged explicitly and implicitly (the node
// load summed and read back, solver/coupling/implicit_friction.hpp). The fluid step
// between calls is not timed (it only refreshes the populations the coupling reads).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "solver/core/ball.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/membrane/cell_points.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/scene/world.hpp"

namespace {

using namespace cytosol;

const LatticeUnits kUnits{1.0, 0.05, 1.0};  // the paper's grid and time step

// A periodic cube of `side_um` with one lattice node per um^3.
struct Coupled {
  World world;
  std::unique_ptr<Fluid> fluid;
  std::unique_ptr<FrictionCoupling> coupling;

  Coupled(double side_um, PointSet points, bool implicit = false) {
    const int n = static_cast<int>(std::ceil(side_um));
    world.domain = Domain{Vec3::Constant(n), {true, true, true}};
    std::mt19937 rng(3);
    std::normal_distribution<double> v(0.0, 1e-3);
    for (Vec3& u : points.v) u = Vec3(v(rng), v(rng), v(rng));
    world.points.push_back(std::move(points));
    FluidParams p;
    p.n = {n, n, n};
    fluid = make_fluid(p);
    coupling = std::make_unique<FrictionCoupling>(*fluid, kUnits);
    coupling->couple(0, 1.0, implicit);
  }
};

void run(benchmark::State& state, Coupled& c) {
  c.fluid->step();
  c.coupling->add_forces(c.world);  // first touch of the scratch arrays, not timed
  c.fluid->step();
  for (auto _ : state) {
    c.coupling->add_forces(c.world);
    state.PauseTiming();
    c.fluid->step();  // new populations: the streamed velocity is computed again
    state.ResumeTiming();
  }
  const auto points = static_cast<double>(c.world.points[0].size());
  state.counters["points/s"] =
      benchmark::Counter(points, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns/point"] = benchmark::Counter(
      points * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["threads"] = omp_get_max_threads();
  state.SetComplexityN(static_cast<std::int64_t>(points));
}

void BM_CouplingCells(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const int side = static_cast<int>(std::ceil(std::cbrt(cells)));
  std::vector<Vec3> centres;
  for (int k = 0; k < cells; ++k)
    centres.push_back(10.0 * Vec3(k % side + 0.5, k / side % side + 0.5, k / side / side + 0.5));
  Coupled c(10.0 * side, make_cell_points(make_rbc(), centres, "rbc"));
  run(state, c);
}
BENCHMARK(BM_CouplingCells)
    ->RangeMultiplier(10)
    ->Range(1, 1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_CouplingSuspension(benchmark::State& state, bool implicit) {
  constexpr double r_h = 0.5, phi = 0.5;
  const double side = std::cbrt(state.range(0) * ball_volume(r_h) / phi);
  PointSet dps;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> at(0.0, std::ceil(side));
  for (std::int64_t i = 0; i < state.range(0); ++i) dps.x.emplace_back(at(rng), at(rng), at(rng));
  dps.resize(dps.x.size());
  Coupled c(side, std::move(dps), implicit);
  run(state, c);
}
void suspension_sizes(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);
  b->UseRealTime()->Complexity(benchmark::oN);
}
BENCHMARK_CAPTURE(BM_CouplingSuspension, explicit, false)->Apply(suspension_sizes);
BENCHMARK_CAPTURE(BM_CouplingSuspension, implicit, true)->Apply(suspension_sizes);

}  // namespace
