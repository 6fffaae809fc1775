// OIF membrane forces of the paper's RBC (1002 nodes, Table A2 coefficients)
// for 1 to 1000 cells in one point set: the whole `membrane` effect, and one
// cell term by term. Counter: nodes/s (items processed); the BigO fit over the
// cell count shows the cost is linear in cells.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/membrane/cell_points.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/mesh/make_rbc.hpp"

namespace {

using namespace cytosol;

// Cells on a cubic grid 10 um apart, every node jittered by up to 0.05 um so
// that every term works (the relaxed shape skips nothing, but is unrepresentative).
World cells_world(const Mesh& rbc, int cells) {
  const int side = static_cast<int>(std::ceil(std::cbrt(cells)));
  std::vector<Vec3> centres;
  for (int c = 0; c < cells; ++c)
    centres.push_back(10.0 * Vec3(c % side, c / side % side, c / side / side));
  World world;
  world.points.push_back(make_cell_points(rbc, centres, "rbc"));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (Vec3& x : world.points[0].x) x += Vec3(jitter(rng), jitter(rng), jitter(rng));
  return world;
}

void BM_MembraneEffect(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const Mesh rbc = make_rbc();
  World world = cells_world(rbc, cells);
  MembraneEffect effect(MembraneModel(rbc, paper_rbc_params()), 0, cells);
  for (auto _ : state) {
    effect.add_forces(world);
    benchmark::DoNotOptimize(world.points[0].f.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * cells * static_cast<std::int64_t>(rbc.nodes.size()));
  state.counters["threads"] = omp_get_max_threads();
  state.SetComplexityN(cells);
}
BENCHMARK(BM_MembraneEffect)
    ->RangeMultiplier(10)
    ->Range(1, 1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Complexity(benchmark::oN);

// One cell, one term at a time (coefficients of the paper's RBC).
void BM_OneCellTerm(benchmark::State& state) {
  const Mesh rbc = make_rbc();
  MembraneParams p;
  const MembraneParams all = paper_rbc_params();
  double MembraneParams::*terms[] = {&MembraneParams::k_s, &MembraneParams::k_b,
                                     &MembraneParams::k_al, &MembraneParams::k_ag,
                                     &MembraneParams::k_v};
  const char* names[] = {"stretching", "bending", "local_area", "global_area", "volume"};
  p.*terms[state.range(0)] = all.*terms[state.range(0)];
  state.SetLabel(names[state.range(0)]);
  const MembraneModel model(rbc, p);
  World world = cells_world(rbc, 1);
  const PointSet& set = world.points[0];
  std::vector<Vec3> f(set.size(), Vec3::Zero());
  for (auto _ : state) {
    model.add_forces(set.x, {}, f);
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rbc.nodes.size()));
}
BENCHMARK(BM_OneCellTerm)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

}  // namespace
