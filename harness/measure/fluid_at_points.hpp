#pragma once
// The fluid's velocity where IB-DC coupled points sit, as the coupling reads it (interpolated
// from the populations the next step collides). For a mesh coupled by a finite friction the
// nodes slip through this fluid: v - u carries the drag the coupling transmits.
#include <span>

#include "solver/core/vec.hpp"
#include "solver/fluid/fluid.hpp"
#include "solver/units/units.hpp"

namespace cytosol::harness {

// The mean x-velocity of the fluid at the points x_um, um/us; 0 for no points.
double mean_fluid_velocity_x(const Fluid& fluid, const LatticeUnits& units,
                             std::span<const Vec3> x_um);

}  // namespace cytosol::harness
