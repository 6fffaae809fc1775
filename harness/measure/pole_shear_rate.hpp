#pragma once
// The shear rate of the drag experiment (Section 5.2.2): "computed from the fluid velocity
// gradient near the top and bottom pole of the sphere, assuming horizontal movement of the
// sphere in the positive x-direction". The paper gives no window; here the slope of the fluid's
// u_x against the distance s from the sphere's surface, fitted on the lines from the centre
// along +y, -y, +z and -z (four poles: by symmetry the same as top and bottom, with twice the
// samples), at s from from_um to to_um every half grid cell, u trilinear from the lattice.
// The immersed boundary smears the surface over about two grid cells, so from_um >= 1 grid
// cell keeps the window in the fluid proper.
#include "solver/core/vec.hpp"
#include "solver/fluid/fluid.hpp"
#include "solver/units/units.hpp"

namespace cytosol::harness {

// -du_x/ds averaged over the four poles, 1/us (positive: the fluid slows away from the
// sphere). Throws std::invalid_argument for an empty or inverted window.
double pole_shear_rate_per_us(const Fluid& fluid, const LatticeUnits& units, const Vec3& centre_um,
                              double radius_um, double from_um, double to_um);

}  // namespace cytosol::harness
