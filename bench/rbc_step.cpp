// Whole steps of the optical-tweezers experiment (Section 6, issue 5), by effect: the 1002-node
// RBC in its periodic 32 x 20 x 16 um fluid box, stretched by the ends, without DPs (phi 0) and
// filled with about 1,400 DPs (phi 0.5, r_h 0.2 um, gamma_DPD 2.5: Table 7). The scene is built
// as the protocol builds it (tweezers_setup), from the full-tier points of
// cases/rbc_release.json at the paper's dt of 0.05 us; counters give the whole step in ms and
// each effect's share in ms per step, MLUPS over the lattice, and the wall hours that point's
// full-tier run would take at this step time:
//   release_full_h      (max_steps + release steps) x step: the stretch runs to its cap, as the
//                       DP-filled cell does (it creeps past the steady test, rbc_stretching.json)
//   release_full_min_h  (min_steps + release steps) x step: the stretch is steady at once
// with release steps = ceil(release_us / dt_us / release_sample_every) x release_sample_every,
// as the protocol runs them.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "bench/scene_timing.hpp"
#include "harness/case_file.hpp"
#include "harness/protocols/tweezers_setup.hpp"
#include "harness/reference.hpp"
#include "harness/snapshot/snapshot_series.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::harness;

// The resolved point of the full tier of cases/rbc_release.json at `phi` and dt = 0.05 us.
Params release_point(double phi) {
  static const Case c = load_case(std::string(CYTOSOL_SOURCE_DIR) + "/cases/rbc_release.json",
                                  References(std::string(CYTOSOL_SOURCE_DIR) + "/reference"));
  for (const json& point : resolve_points(c, "full", json::object()))
    if (point.at("phi").get<double>() == phi && point.at("dt_us").get<double>() == 0.05)
      return Params(point, c.effects);
  throw std::runtime_error("rbc_release.json has no full-tier point at phi " + std::to_string(phi) +
                           ", dt_us 0.05");
}

void BM_RbcStep(benchmark::State& state, double phi, bool watched) {
  const Params p = release_point(phi);
  // As the protocol runs a point that asks for no snapshots: watched for the last picture only.
  SnapshotSeries series((std::filesystem::temp_directory_path() / "bench_rbc.unasked").string(),
                        {});
  const double step_s = bench::time_scene_steps(state, [&](Scene& scene) -> const Fluid& {
    const TweezersScene t = add_tweezers_scene(scene, p);
    if (watched) series.watch(scene, t.fluid_setup.units);
    state.counters["DPs"] = t.dps ? double(scene.world.points[t.dps->set].size()) : 0.0;
    return *t.fluid;
  });
  const auto every = std::int64_t(p.integer("release_sample_every"));
  const auto release_steps =
      std::int64_t(std::ceil(p.num("release_us") / p.num("dt_us") / double(every))) * every;
  const double max_steps = double(p.integer("max_steps") + release_steps);
  const double min_steps = double(p.integer("min_steps") + release_steps);
  state.counters["release_full_steps"] = max_steps;
  state.counters["release_full_h"] = max_steps * step_s / 3600.0;
  state.counters["release_full_min_h"] = min_steps * step_s / 3600.0;
}

// phi 0: the cell without DPs (Figure 6's phi = 0); phi 0.5: Table 7's first suspension,
// 1392 DPs as seeded by the protocol. _watched: with the snapshot series of a point that asks
// for none attached (issue 34: it must cost nothing).
BENCHMARK_CAPTURE(BM_RbcStep, phi0, 0.0, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RbcStep, phi0_watched, 0.0, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RbcStep, phi0_5, 0.5, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RbcStep, phi0_5_watched, 0.5, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
