#pragma once
// What the scenes of one point cost, for the result's `cost` and `effects`: a protocol hands
// each scene to add() once it ran (or a cost carried over from an earlier run of the point).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "harness/schema.hpp"

namespace cytosol {
class Scene;
}

namespace cytosol::harness {

struct PointCost {
  std::vector<std::string> effects;  // the effects that were built and ran, first seen first
  std::int64_t steps = 0;
  double fluid_node_updates = 0;              // for MLUPS
  std::map<std::string, double> by_effect_s;  // the scenes' Scene::cost_by_effect_s, summed

  // The scene's effects, its steps (world.step: a resumed scene's too), its fluid's node
  // updates and its time by effect.
  void add(const Scene& scene);
  void add(const PointCost& other);
};

void to_json(json& j, const PointCost& c);
void from_json(const json& j, PointCost& c);

}  // namespace cytosol::harness
