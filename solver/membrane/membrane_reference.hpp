#pragma once
// The relaxed state of one cell's membrane, from the mesh as generated or
// loaded: what every OIF term compares the current shape against.
#include <span>
#include <vector>

#include "solver/mesh/edges.hpp"
#include "solver/mesh/mesh.hpp"

namespace cytosol {

struct MembraneReference {
  std::vector<Vec3> x0_um;  // relaxed node positions
  std::vector<Triangle> triangles;
  std::vector<EdgeWings> edges;  // one local bond per edge B-C, wings A and D
  std::vector<double> r0_um;     // per edge
  std::vector<double> theta0;    // per edge, dihedral angle (flat = pi), rad
  std::vector<double> A0_um2;    // per triangle
  double S0_um2 = 0.0;           // total area
  double V0_um3 = 0.0;           // enclosed volume

  int nodes() const { return static_cast<int>(x0_um.size()); }
};

// Throws std::invalid_argument with check_mesh's problem unless the mesh is a
// closed, oriented, outward manifold of sphere topology.
MembraneReference relaxed_reference(const Mesh& relaxed);

}  // namespace cytosol
