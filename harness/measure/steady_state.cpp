#include "harness/measure/steady_state.hpp"

#include <cmath>
#include <vector>

#include "harness/checkpoint.hpp"

namespace cytosol::harness {
namespace {

double relative_change(double now, double then) {
  return std::abs(now - then) / std::max(std::abs(now), 1e-300);
}

}  // namespace

std::vector<KeySpec> steady_parameters(const SteadyDefaults& d) {
  std::vector<KeySpec> keys = {
      integer("check_every", d.check_every, "steps between probes of " + d.probe, 1, 1e7),
      positive("steady_tol", "", d.steady_tol,
               "relative change of " + d.probe + " per probe that counts as steady", 1.0)};
  if (d.steady_halfway_tol)
    keys.push_back(number("steady_halfway_tol", "", *d.steady_halfway_tol,
                          "relative change of " + d.probe +
                              " since half the run that counts as steady too (a creep slower "
                              "than the probes: a jammed cytosol); 0: the per-probe test alone",
                          0.0, 1.0));
  if (d.min_steps)
    keys.push_back(integer("min_steps", *d.min_steps,
                           "steps before the steady test may stop the run", 0, 1e9));
  keys.push_back(
      integer("max_steps", d.max_steps, "the run stops here if not yet steady", 1, 1e10));
  return keys;
}

SteadyCriterion steady_criterion(const Params& p) {
  const json& v = p.values();
  return {.every = p.integer("check_every"),
          .rel_tol = p.num("steady_tol"),
          .halfway_tol = v.contains("steady_halfway_tol") ? p.num("steady_halfway_tol") : 0.0,
          .min_steps = v.contains("min_steps") ? v.at("min_steps").get<std::int64_t>() : 0,
          .max_steps = v.at("max_steps").get<std::int64_t>()};
}

SteadyState run_to_steady(Scene& scene, const std::function<double()>& probe,
                          const SteadyCriterion& c, Progress& progress,
                          const SteadyCheckpoint& checkpoint) {
  SteadyState s;
  progress.begin(c.max_steps);
  PointCheckpoint& cp = progress.checkpoint();
  std::vector<double> values;  // the probe after 0, every, 2 every, ... steps
  const json resumed = checkpoint.stage.empty() ? json() : cp.resume(scene, checkpoint.stage);
  if (resumed.is_null()) {
    values.push_back(probe());
  } else {
    s.steps = resumed.at("steps").get<std::int64_t>();
    resumed.at("values").get_to(values);
    s.change_rel = resumed.at("change_rel").get<double>();
    s.halfway_rel = resumed.at("halfway_rel").get<double>();
    if (checkpoint.load) checkpoint.load(resumed.at("caller"));
  }
  while (s.steps < c.max_steps) {
    scene.run(c.every);
    s.steps += c.every;
    progress.update(s.steps);
    values.push_back(probe());
    const std::size_t last = values.size() - 1;
    s.change_rel = relative_change(values[last], values[last - 1]);
    s.halfway_rel = relative_change(values[last], values[last / 2]);
    if (s.steps >= c.min_steps && s.change_rel <= c.rel_tol &&
        (c.halfway_tol <= 0 || s.halfway_rel <= c.halfway_tol)) {
      s.converged = true;
      break;
    }
    if (!checkpoint.stage.empty())
      cp.boundary(scene, checkpoint.stage,
                  {{"steps", s.steps},
                   {"values", values},
                   {"change_rel", s.change_rel},
                   {"halfway_rel", s.halfway_rel},
                   {"caller", checkpoint.save ? checkpoint.save() : json()}});
  }
  return s;
}

}  // namespace cytosol::harness
