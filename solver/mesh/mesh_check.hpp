#pragma once
// Is a triangle list a closed, oriented, manifold surface of sphere topology
// with outward normals? What the membrane model needs of its mesh.
#include <string>

#include "solver/mesh/mesh.hpp"

namespace cytosol {

struct MeshReport {
  int nodes = 0;
  int triangles = 0;
  int edges = 0;
  int euler_characteristic = 0;  // nodes - edges + triangles; 2 for a sphere
  bool indices_valid = false;    // in range, three distinct per triangle, every node used
  bool closed = false;           // no edge with a single triangle
  bool manifold = false;         // no edge with more than two triangles, one fan per node
  bool oriented = false;         // neighbours run their shared edge in opposite directions
  bool outward = false;          // enclosed volume > 0
  std::string problem;           // the first problem found; empty when all holds

  bool closed_surface() const { return problem.empty(); }
};

MeshReport check_mesh(const Mesh& mesh);

}  // namespace cytosol
