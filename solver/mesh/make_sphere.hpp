#pragma once
// A sphere of radius_um centred at the origin with exactly `nodes` nodes
// (>= 12): the icosphere for 10 f^2 + 2 nodes, else the Fibonacci sphere (the
// paper's 304-node sphere of R = 3 um). See icosphere.hpp.
#include "solver/mesh/mesh.hpp"

namespace cytosol {

// Throws std::invalid_argument for nodes < 12 or radius_um <= 0.
Mesh make_sphere(double radius_um, int nodes);

}  // namespace cytosol
