// Whole steps of the drag experiments (Section 5.2.2), by effect: the Stokes sweep's sphere
// in an empty cube of side L (Table 2) and the sphere in a DP suspension (Table 4). Each
// scene is built as its protocol builds it, from the protocol's defaults; counters give the
// whole step in ms and each effect's share in ms per step, and MLUPS over the lattice.
#include <benchmark/benchmark.h>

#include <string>

#include "bench/scene_timing.hpp"
#include "harness/protocols/drag_setup.hpp"
#include "harness/protocols/registry.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::harness;

// The protocol's defaults with `box_um` (and `phi`, for the suspension) and `extra` set.
Params defaults(const std::string& protocol, double box_um, double phi,
                json extra = json::object()) {
  json v = json::object();
  for (const KeySpec& k : find_protocol(protocol)->parameters) v[k.key] = k.default_value;
  v["box_um"] = box_um;
  if (v.contains("phi")) v["phi"] = phi;
  v.update(extra);
  return Params(v, {});
}

void BM_DragStepEmptyBox(benchmark::State& state) {
  const Params p = defaults("drag_sphere", double(state.range(0)), 0.0);
  bench::time_scene_steps(
      state, [&](Scene& scene) -> const Fluid& { return *add_dragged_sphere(scene, p).fluid; });
}

// Arguments: L; the sphere's grip on the DPs (outer_gamma_dpd, nN s/m); the DP-fluid friction
// (0: the protocol's fixed 0.5 nN s/m, explicit; 1: Stokes' 6 pi eta r_h, implicit).
void BM_DragStepInSuspension(benchmark::State& state) {
  json extra = {{"outer_gamma_dpd", double(state.range(1))}};
  if (state.range(2) == 1)
    extra.update({{"dp_coupling_rule", "stokes"}, {"dp_coupling_exchange", "implicit"}});
  const Params p = defaults("drag_in_suspension", double(state.range(0)), 0.5, extra);
  bench::time_scene_steps(state, [&](Scene& scene) -> const Fluid& {
    DraggedSphere d = add_dragged_sphere(scene, p);
    const SphereInSuspension s = add_suspension_around_sphere(scene, d, p);
    state.counters["DPs"] = double(scene.world.points[s.dp_set].size());
    return *d.fluid;
  });
}

// Argument: the cube side L in um (1 um grid, the paper's sphere R = 3 um, 304 nodes).
BENCHMARK(BM_DragStepEmptyBox)
    ->ArgName("L_um")
    ->Arg(50)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// L = 24: near the quick tier's box, phi = 0.5, r_h = 0.5 um (about 13,000 DPs); the case's
// model (no grip, 0.5 nN s/m) and the probes of drag_in_suspension's notes (f) and (g).
BENCHMARK(BM_DragStepInSuspension)
    ->ArgNames({"L_um", "grip", "stokes"})
    ->Args({24, 0, 0})
    ->Args({24, 3, 0})
    ->Args({24, 0, 1})
    ->Args({24, 3, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
