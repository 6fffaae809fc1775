#pragma once
// Fluid parameters shared by every protocol with a lattice, and the one place
// that turns them into lattice units (solver/units) and FluidParams.
#include <array>
#include <initializer_list>
#include <vector>

#include "harness/protocol.hpp"
#include "solver/fluid/fluid.hpp"
#include "solver/scene/scene.hpp"
#include "solver/units/units.hpp"

namespace cytosol::harness {

std::vector<KeySpec> fluid_parameters();

struct FluidSetup {
  LatticeUnits units;
  FluidParams params;
  Vec3 box_um;
};

// A box of `size_um` (a whole number of grid cells on each axis) with walls on
// the axes flagged; throws BadInput when the box does not fit the grid.
FluidSetup fluid_setup(const Params& p, const Vec3& size_um, std::array<bool, 3> walls);

// The scene's time step and box, periodic on the axes without walls.
void set_box(Scene& scene, const FluidSetup& fs);
// Builds the lattice as the scene's fluid effect.
Fluid& add_fluid(Scene& scene, const FluidSetup& fs);

// A protocol's parameters from its groups, in order (the shared groups first, its own last).
std::vector<KeySpec> concat(std::initializer_list<std::vector<KeySpec>> groups);

}  // namespace cytosol::harness
