#pragma once
// Edges of a triangle list.
#include <array>
#include <span>
#include <vector>

#include "solver/mesh/mesh.hpp"

namespace cytosol {

// Undirected edges {lo, hi} (lo < hi), each once, sorted.
std::vector<std::array<int, 2>> unique_edges(std::span<const Triangle> triangles);

// One bending/stretching bond per edge B-C: A is the third vertex of the
// triangle that runs B -> C, D that of the triangle that runs C -> B, so the
// two triangles are (A, B, C) and (D, C, B). Also the indices of both triangles.
struct EdgeWings {
  int b, c, a, d;
  int t_abc, t_dcb;
};

// Every edge with its wings, ordered as unique_edges. Throws std::invalid_argument
// naming the edge unless the triangles form a closed, consistently oriented
// surface (each directed edge once, its reverse once).
std::vector<EdgeWings> edge_wings(std::span<const Triangle> triangles);

}  // namespace cytosol
