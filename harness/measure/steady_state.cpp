#include "harness/measure/steady_state.hpp"

#include <cmath>

namespace cytosol::harness {

SteadyState run_to_steady(Scene& scene, const std::function<double()>& probe, std::int64_t every,
                          double rel_tol, std::int64_t min_steps, std::int64_t max_steps,
                          Progress& progress) {
  SteadyState s;
  progress.begin(max_steps);
  double previous = probe();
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
  }
  return s;
}

}  // namespace cytosol::harness
