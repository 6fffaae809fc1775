#include "harness/effects.hpp"

#include <algorithm>
#include <stdexcept>

#include "solver/confinement/confinement_effect.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/external/layer_force.hpp"
#include "solver/external/point_loads.hpp"
#include "solver/fluid/fluid_effect.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/particles/particle_effect.hpp"

namespace cytosol::harness {
namespace {

std::vector<EffectEntry>& registry() {
  static std::vector<EffectEntry> all = {
      {std::string(FluidEffect::kName),
       "the D3Q19 lattice-Boltzmann fluid and the no-slip walls of its box "
       "(solver/fluid/fluid_effect.hpp)"},
      {std::string(MembraneEffect::kName),
       "the OIF membrane forces of each cell (solver/membrane/membrane_effect.hpp)"},
      {std::string(particles::ParticleEffect::kName),
       "the DP pair forces and their walls (solver/particles/particle_effect.hpp)"},
      {std::string(confinement::ConfinementEffect::kName),
       "the DP-membrane repulsion F*_soft (solver/confinement/confinement_effect.hpp)"},
      {std::string(FrictionCoupling::kName),
       "the IB-DC friction of points with the fluid (solver/coupling/friction_coupling.hpp)"},
      {std::string(LayerForce::kName),
       "a force density on one layer of fluid nodes (solver/external/layer_force.hpp)"},
      {std::string(PointLoads::kName),
       "applied forces on groups of points (solver/external/point_loads.hpp)"},
  };
  return all;
}

}  // namespace

const std::vector<EffectEntry>& effects() { return registry(); }

const EffectEntry* find_effect(std::string_view name) {
  for (const auto& e : registry())
    if (e.name == name) return &e;
  return nullptr;
}

void register_effect(EffectEntry e) {
  if (find_effect(e.name)) throw std::logic_error("effect " + e.name + " is registered twice");
  registry().push_back(std::move(e));
}

std::string renamed_effect(std::string_view name) {
  if (name == "external")
    return "external named two effects: write layer_force (a force on a layer of fluid nodes) or "
           "point_loads (forces on points)";
  if (name == "walls")
    return "walls is not an effect: the no-slip walls belong to the fluid's box (remove it)";
  return {};
}

}  // namespace cytosol::harness
