#pragma once
// The whole-step timing of a protocol's scene, shared by the whole-step benchmarks
// (drag_step.cpp, rbc_step.cpp): counters step_ms, MLUPS over the lattice and <effect>_ms,
// each effect's share of a step.
#include <benchmark/benchmark.h>

#include <chrono>

#include "solver/fluid/fluid.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::bench {

// `build(scene)` fills an empty scene and returns its lattice; the scene is checked, stepped a
// little, then scene.step() is timed. The per-effect counters are the differences of
// Scene::cost_by_effect_s over the timed steps. Returns the seconds per step.
template <class Build>
double time_scene_steps(benchmark::State& state, Build build) {
  Scene scene;
  const Fluid& fluid = build(scene);
  scene.check_time_step();
  scene.run(20);  // warm the caches and neighbour lists before timing
  const auto before = scene.cost_by_effect_s();
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) scene.step();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double steps = double(state.iterations());
  state.counters["step_ms"] = seconds / steps * 1e3;
  state.counters["MLUPS"] = double(fluid.nodes()) * steps / seconds * 1e-6;
  for (const auto& [effect, s] : scene.cost_by_effect_s())
    state.counters[effect + "_ms"] =
        (s - (before.contains(effect) ? before.at(effect) : 0.0)) / steps * 1e3;
  return seconds / steps;
}

}  // namespace cytosol::bench
