#pragma once
// Small lattices the fluid tests share.
#include "solver/fluid/fluid.hpp"

namespace cytosol::test {

// A channel of height h nodes between walls normal to `wall_axis`; the other
// axes are periodic with `width` nodes.
inline FluidParams channel(int wall_axis, int h, int width, double tau, Collision collision) {
  FluidParams p;
  p.n = {width, width, width};
  p.n[wall_axis] = h;
  p.tau = tau;
  p.collision = collision;
  p.walls[wall_axis].present = true;
  return p;
}

inline double viscosity(double tau) { return (tau - 0.5) / 3.0; }

// Node index along an axis, as a coordinate: node centres at k + 1/2.
inline double centre(int k) { return k + 0.5; }

}  // namespace cytosol::test
