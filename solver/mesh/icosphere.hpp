#pragma once
// Unit spheres: the icosahedron refined to frequency f (every face cut into f^2
// triangles, nodes projected radially: 10 f^2 + 2 nodes, 20 f^2 triangles; the
// group's 1002-node sphere is f = 10), and the golden-spiral (Fibonacci) point
// set triangulated by its convex hull, for any node count.
#include "solver/mesh/mesh.hpp"

namespace cytosol {

// Throws std::invalid_argument for frequency < 1.
Mesh make_icosphere(int frequency);

// Points z_i = 1 - (2 i + 1) / n at golden-angle steps in azimuth; n >= 12.
Mesh make_fibonacci_sphere(int nodes);

// The icosphere when nodes = 10 f^2 + 2, else the Fibonacci sphere.
Mesh make_unit_sphere(int nodes);

}  // namespace cytosol
