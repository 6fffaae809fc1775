#pragma once
// What the OIF terms read of one cell's triangles at its current shape, computed once per
// step and shared: bending reads the normals (each triangle is a wing of three hinges), local
// and global area the areas, volume the normals and the enclosed volume. Before, each term
// recomputed them (bending alone two cross products per edge, 6000 per step on the 1002-node
// RBC).
#include <span>
#include <vector>

#include "solver/mesh/mesh.hpp"

namespace cytosol {

struct CellGeometry {
  std::vector<Vec3> normal;           // per triangle (x1 - x0) x (x2 - x0): outward, |n| = 2 A
  std::vector<double> inv_normal_sq;  // per triangle 1 / |n|^2
  std::vector<double> area_um2;       // per triangle
  double total_area_um2 = 0.0;        // S
  double volume_um3 = 0.0;            // V, positive for an outward surface
};

// Refills g for the nodes x, reusing its storage.
void measure_cell(std::span<const Vec3> x, std::span<const Triangle> triangles, CellGeometry& g);

}  // namespace cytosol
