#pragma once
// Runs a scene until a probe stops changing: the steady state of a viscometer.
#include <cstdint>
#include <functional>

#include "harness/progress.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {

struct SteadyState {
  std::int64_t steps = 0;
  bool converged = false;
  double change_rel = 0;  // relative change of the probe over the last interval
};

// Steps in blocks of `every` until |probe - previous| <= rel_tol |probe|, at
// least `min_steps` and at most `max_steps`.
SteadyState run_to_steady(Scene& scene, const std::function<double()>& probe, std::int64_t every,
                          double rel_tol, std::int64_t min_steps, std::int64_t max_steps,
                          Progress& progress);

}  // namespace cytosol::harness
