#pragma once
// What the watchdog and the measurements read off one cell's shape.
#include <span>

#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

struct MembraneDiagnostics {
  double area_um2 = 0.0;
  double volume_um3 = 0.0;
  double min_edge_ratio = 1.0;  // lambda = L / r0 over the edges
  double max_edge_ratio = 1.0;
  int max_ratio_edge = -1;  // the edge of max_edge_ratio
  int min_ratio_edge = -1;
  // Triangles whose normal is opposite (negative dot product) to the normals of
  // all three neighbours: folded over. Rotation invariant, zero on any sane cell.
  int inverted_triangles = 0;
  int first_non_finite_node = -1;  // -1 when every position is finite
};

// Geometric measures are computed only when every position is finite.
MembraneDiagnostics diagnose(const MembraneReference& ref, std::span<const Vec3> x);

}  // namespace cytosol
