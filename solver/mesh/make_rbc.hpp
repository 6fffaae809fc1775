#pragma once
// The Evans-Fung biconcave red blood cell, short axis z, centred at the origin:
//   z = +-(R0 / 2) sqrt(1 - rho^2) (c0 + c2 rho^2 + c4 rho^4),  rho = r / R0.
#include "solver/mesh/mesh.hpp"

namespace cytosol {

struct EvansFung {
  double R0_um = 3.91;  // disc radius: diameter 7.82 um
  double c0 = 0.207161;
  double c2 = 2.002558;
  double c4 = -1.122762;

  // Meridian by the angle t in [0, pi/2] from the pole to the rim (rho = sin t),
  // smooth up to the rim where z(rho) has a vertical tangent.
  double r_um(double t) const;
  double half_thickness_um(double t) const;
};

// A unit sphere of `nodes` nodes (the icosphere of frequency 10 for 1002, see
// icosphere.hpp) mapped onto the shape of the given diameter. The map keeps the
// azimuth and sends the polar angle from the nearer pole, theta in [0, pi/2],
// to the meridian point whose arclength from the pole is the same fraction of
// the pole-to-rim arclength: meridional spacing stays uniform, so triangles at
// the thin rim are not squashed as they are when rho is kept. Shape quality
// 4 sqrt(3) A / (l1^2 + l2^2 + l3^2) (1 = equilateral) for 1002 nodes: worst
// 0.91, mean 0.98; keeping rho gives worst 0.75, an equal-area map 0.86.
// Throws std::invalid_argument for nodes < 12 or diameter_um <= 0.
Mesh make_rbc(int nodes = 1002, double diameter_um = 7.82);

}  // namespace cytosol
