#pragma once
// Runs a scene until a probe stops changing: the steady state of a viscometer.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "harness/progress.hpp"
#include "harness/protocol.hpp"
#include "harness/schema.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {

struct SteadyState {
  std::int64_t steps = 0;
  bool converged = false;
  double change_rel = 0;   // relative change of the probe over the last interval
  double halfway_rel = 0;  // relative change since the probe nearest half the steps
};

// When a run counts as steady: the probe changed by at most rel_tol over the last
// `every` steps, and by at most halfway_tol since half the steps run so far (0: no such
// test), after at least min_steps and at most max_steps. The first test alone stops a
// creep slower than `every` can show (a jammed cytosol: d_a rising 1e-4 per probe for
// 50 ms); the second sees any time scale up to the run's own length.
struct SteadyCriterion {
  std::int64_t every;
  double rel_tol;
  double halfway_tol;
  std::int64_t min_steps, max_steps;
};

// The steady-state keys, defined once for every protocol that runs to a steady state:
// check_every, steady_tol, steady_halfway_tol, min_steps, max_steps, with the protocol's
// defaults. A key whose default is nullopt is left out: without steady_halfway_tol there is no
// halfway test, without min_steps the test may stop the run from the first probe on.
struct SteadyDefaults {
  std::string probe;  // what is probed, for the docs: "the sphere's velocity"
  std::int64_t check_every;
  double steady_tol;
  std::optional<double> steady_halfway_tol;
  std::optional<std::int64_t> min_steps;
  std::int64_t max_steps;
};
std::vector<KeySpec> steady_parameters(const SteadyDefaults& defaults);
// The criterion of a point with those keys.
SteadyCriterion steady_criterion(const Params& p);

// Opt-in in-point checkpointing of the loop (progress.checkpoint(), harness/checkpoint.hpp)
// under the stage name `stage`; a probe that records a series must hand it over as
// `save` / `load`, so a resumed run carries on with the same series.
struct SteadyCheckpoint {
  SteadyCheckpoint(std::string stage = {}, std::function<json()> save = {},
                   std::function<void(const json&)> load = {})
      : stage(std::move(stage)), save(std::move(save)), load(std::move(load)) {}
  std::string stage;
  std::function<json()> save;
  std::function<void(const json&)> load;
};

// Steps in blocks of `every` until the criterion holds.
SteadyState run_to_steady(Scene& scene, const std::function<double()>& probe,
                          const SteadyCriterion& criterion, Progress& progress,
                          const SteadyCheckpoint& checkpoint = SteadyCheckpoint());

}  // namespace cytosol::harness
