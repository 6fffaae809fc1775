#pragma once
// Whole-surface measures of nodes x (um) and triangles (indices into x).
#include <span>
#include <vector>

#include "solver/mesh/mesh.hpp"
#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {

struct AreaVolume {
  double area_um2;
  double volume_um3;  // positive for a closed, outward-oriented surface
};

// Both in one pass over the triangles, calling visit(t, n, area_um2) with each triangle's
// twice-area normal n (triangle_geometry.hpp) and area for those who keep them. The volume sums
// tetrahedra on a node of the surface rather than the origin, (x0 - o) . n / 6: no cancellation
// for a cell far from the origin.
template <class Visit>
AreaVolume area_and_volume(std::span<const Vec3> x, std::span<const Triangle> triangles,
                           Visit&& visit) {
  AreaVolume out{0.0, 0.0};
  if (x.empty()) return out;
  const Vec3& o = x.front();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    const Vec3 n = twice_area_normal(x[tri[0]], x[tri[1]], x[tri[2]]);
    const double area = 0.5 * n.norm();
    visit(t, n, area);
    out.area_um2 += area;
    out.volume_um3 += (x[tri[0]] - o).dot(n);
  }
  out.volume_um3 /= 6.0;
  return out;
}
AreaVolume area_and_volume(std::span<const Vec3> x, std::span<const Triangle> triangles);
inline AreaVolume area_and_volume(const Mesh& m) { return area_and_volume(m.nodes, m.triangles); }

// Area of each triangle, um^2.
std::vector<double> triangle_areas(std::span<const Vec3> x, std::span<const Triangle> triangles);

// Mean length of the distinct edges, um.
double mean_edge_length(const Mesh& m);

// Mean of the nodes (not the volume centroid), um.
Vec3 node_centroid(std::span<const Vec3> x);

}  // namespace cytosol
