// DP suspensions at phi = 0.5, r_h = 0.5 um (the drag experiment's, Section 5.2.2) in a
// periodic cube sized for N: the pair forces alone (soft sphere + DPD, gamma 3), one whole
// scene step, and relaxation iterations. Counter: particle-steps per second; the BigO fit
// over N shows the cost is linear. Its peer, LAMMPS pair dpd at T = 0 and pair soft on the
// same seeding, runs beside BM_SceneStep in bench/peers/run.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "solver/core/ball.hpp"
#include "solver/particles/particle_effect.hpp"
#include "solver/particles/seeding.hpp"
#include "solver/scene/scene.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::particles;

constexpr double kRh = 0.5, kPhi = 0.5, kGamma = 3.0;

Domain cube_for(std::int64_t n) {
  const double v_dp = ball_volume(kRh);
  return Domain{Vec3::Constant(std::cbrt(static_cast<double>(n) * v_dp / kPhi)),
                {true, true, true}};
}

// Random uniform positions (the harshest case: about four partners within 2 r_h per DP)
// or a jittered cubic lattice (a relaxed suspension: partners near contact), and random
// velocities of 1 mm/s.
PointSet dps(const Domain& box, std::int64_t n, bool lattice) {
  PointSet s;
  s.x = seed_uniform(box, static_cast<std::size_t>(n), 1);
  s.resize(s.x.size());
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 1e-3);
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  const double a = box.length_um[0] / side;
  for (std::int64_t i = 0; i < n; ++i) {
    if (lattice)
      s.x[i] = a * Vec3(i % side + 0.5, i / side % side + 0.5, i / side / side + 0.5) +
               Vec3(g(rng), g(rng), g(rng)) * 100.0;
    s.v[i] = Vec3(g(rng), g(rng), g(rng));
  }
  return s;
}

void count(benchmark::State& state, double steps_per_iteration) {
  using benchmark::Counter;
  const double n = static_cast<double>(state.range(0));
  state.counters["particle_steps/s"] =
      Counter(n * steps_per_iteration, Counter::kIsIterationInvariantRate);
  state.counters["threads"] = omp_get_max_threads();
  state.SetComplexityN(state.range(0));
}

void BM_PairForces(benchmark::State& state) {
  World w;
  w.domain = cube_for(state.range(0));
  w.points.push_back(dps(w.domain, state.range(0), false));
  ParticleEffect effect(0, paper_particles(kRh, kGamma, "soft_sphere"));
  effect.add_forces(w);  // builds the list
  for (auto _ : state) {
    effect.add_forces(w);
    benchmark::DoNotOptimize(w.points[0].f.data());
  }
  count(state, 1.0);
  state.counters["pairs/DP"] = static_cast<double>(effect.last_pairs().pairs) / state.range(0);
}

void BM_SceneStep(benchmark::State& state) {
  Scene scene;
  scene.world.domain = cube_for(state.range(0));
  scene.world.points.push_back(dps(scene.world.domain, state.range(0), true));
  auto& effect =
      scene.add(std::make_unique<ParticleEffect>(0, paper_particles(kRh, kGamma, "soft_sphere")));
  scene.step();
  for (auto _ : state) scene.step();
  count(state, 1.0);
  state.counters["builds/step"] =
      static_cast<double>(effect.list_builds()) / static_cast<double>(scene.world.step);
}

void BM_RelaxStep(benchmark::State& state) {
  constexpr int kIterations = 10;  // per call, one list build included
  const Domain box = cube_for(state.range(0));
  std::vector<Vec3> x = seed_uniform(box, static_cast<std::size_t>(state.range(0)), 3);
  RelaxParams p = paper_relaxation(kRh);
  p.max_iterations = kIterations;
  p.force_tol_rel = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(relax(box, x, p));
  count(state, kIterations);
}

// 1e4, 1e5 and 1e6 DPs; with --benchmark_repetitions, "min" is the run least disturbed on
// a shared machine.
void sizes(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
  b->Complexity(benchmark::oN);
  b->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

BENCHMARK(BM_PairForces)->Apply(sizes);
BENCHMARK(BM_SceneStep)->Apply(sizes);
BENCHMARK(BM_RelaxStep)->Apply(sizes);

}  // namespace
