#include "harness/point_cost.hpp"

#include <algorithm>

#include "solver/fluid/fluid_effect.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {

void PointCost::add(const PointCost& other) {
  for (const auto& e : other.effects)
    if (std::find(effects.begin(), effects.end(), e) == effects.end()) effects.push_back(e);
  steps += other.steps;
  fluid_node_updates += other.fluid_node_updates;
  for (const auto& [effect, s] : other.by_effect_s) by_effect_s[effect] += s;
}

void PointCost::add(const Scene& scene) {
  PointCost c{.effects = scene.effect_names(),
              .steps = scene.world.step,
              .fluid_node_updates = 0,
              .by_effect_s = scene.cost_by_effect_s()};
  for (const FluidEffect* f : scene.effects_of<FluidEffect>())
    c.fluid_node_updates += double(f->fluid().nodes()) * double(c.steps);
  add(c);
}

void to_json(json& j, const PointCost& c) {
  j = {{"effects", c.effects},
       {"steps", c.steps},
       {"fluid_node_updates", c.fluid_node_updates},
       {"by_effect_s", c.by_effect_s}};
}

void from_json(const json& j, PointCost& c) {
  j.at("effects").get_to(c.effects);
  j.at("steps").get_to(c.steps);
  j.at("fluid_node_updates").get_to(c.fluid_node_updates);
  j.at("by_effect_s").get_to(c.by_effect_s);
}

}  // namespace cytosol::harness
