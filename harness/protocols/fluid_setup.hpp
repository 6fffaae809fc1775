#pragma once
// Fluid parameters shared by every protocol with a lattice, and the one place
// that turns them into lattice units (solver/units) and FluidParams.
#include <array>
#include <vector>

#include "harness/protocol.hpp"
#include "solver/fluid/fluid.hpp"
#include "solver/units/units.hpp"

namespace cytosol::harness {

std::vector<KeySpec> fluid_parameters();

struct FluidSetup {
  LatticeUnits units;
  FluidParams params;
};

// A box of `size_um` (a whole number of grid cells on each axis) with walls on
// the axes flagged; throws BadInput when the box does not fit the grid.
FluidSetup fluid_setup(const Params& p, const Vec3& size_um, std::array<bool, 3> walls);

// Concatenates parameter lists (protocol-specific ones after the shared ones).
std::vector<KeySpec> concat(std::vector<KeySpec> a, const std::vector<KeySpec>& b);

}  // namespace cytosol::harness
