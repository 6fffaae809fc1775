#include "harness/measure/steady_state.hpp"

#include <cmath>

#include "harness/checkpoint.hpp"

namespace cytosol::harness {

SteadyState run_to_steady(Scene& scene, const std::function<double()>& probe, std::int64_t every,
                          double rel_tol, std::int64_t min_steps, std::int64_t max_steps,
                          Progress& progress, const SteadyCheckpoint& checkpoint) {
  SteadyState s;
  progress.begin(max_steps);
  PointCheckpoint& cp = progress.checkpoint();
  double previous = 0;
  const json resumed = checkpoint.stage.empty() ? json() : cp.resume(scene, checkpoint.stage);
  if (resumed.is_null()) {
    previous = probe();
  } else {
    s.steps = resumed.at("steps").get<std::int64_t>();
    previous = resumed.at("previous").get<double>();
    s.change_rel = resumed.at("change_rel").get<double>();
    if (checkpoint.load) checkpoint.load(resumed.at("caller"));
  }
  while (s.steps < max_steps) {
    scene.run(every);
    s.steps += every;
    progress.update(s.steps);
    const double now = probe();
    s.change_rel = std::abs(now - previous) / std::max(std::abs(now), 1e-300);
    previous = now;
    if (s.steps >= min_steps && s.change_rel <= rel_tol) {
      s.converged = true;
      break;
    }
    if (!checkpoint.stage.empty())
      cp.boundary(scene, checkpoint.stage,
                  {{"steps", s.steps}, {"previous", previous}, {"change_rel", s.change_rel},
                   {"caller", checkpoint.save ? checkpoint.save() : json()}});
  }
  return s;
}

}  // namespace cytosol::harness
