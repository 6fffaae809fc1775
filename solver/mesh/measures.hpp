#pragma once
// Whole-surface measures of nodes x (um) and triangles (indices into x).
#include <span>
#include <vector>

#include "solver/mesh/mesh.hpp"

namespace cytosol {

struct AreaVolume {
  double area_um2;
  double volume_um3;  // positive for a closed, outward-oriented surface
};

// Both in one pass over the triangles.
AreaVolume area_and_volume(std::span<const Vec3> x, std::span<const Triangle> triangles);
inline AreaVolume area_and_volume(const Mesh& m) { return area_and_volume(m.nodes, m.triangles); }

// Area of each triangle, um^2.
std::vector<double> triangle_areas(std::span<const Vec3> x, std::span<const Triangle> triangles);

// Mean length of the distinct edges, um.
double mean_edge_length(const Mesh& m);

// Mean of the nodes (not the volume centroid), um.
Vec3 node_centroid(std::span<const Vec3> x);

}  // namespace cytosol
