#pragma once
// Runs a scene until a probe stops changing: the steady state of a viscometer.
#include <cstdint>
#include <functional>
#include <string>

#include "harness/progress.hpp"
#include "harness/schema.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {

struct SteadyState {
  std::int64_t steps = 0;
  bool converged = false;
  double change_rel = 0;  // relative change of the probe over the last interval
};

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

// Steps in blocks of `every` until |probe - previous| <= rel_tol |probe|, at
// least `min_steps` and at most `max_steps`.
SteadyState run_to_steady(Scene& scene, const std::function<double()>& probe, std::int64_t every,
                          double rel_tol, std::int64_t min_steps, std::int64_t max_steps,
                          Progress& progress, const SteadyCheckpoint& checkpoint = SteadyCheckpoint());

}  // namespace cytosol::harness
