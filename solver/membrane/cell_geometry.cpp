#include "solver/membrane/cell_geometry.hpp"

#include <cmath>

#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {

void measure_cell(std::span<const Vec3> x, std::span<const Triangle> triangles, CellGeometry& g) {
  const std::size_t n = triangles.size();
  g.normal.resize(n);
  g.inv_normal_sq.resize(n);
  g.area_um2.resize(n);
  g.total_area_um2 = 0.0;
  g.volume_um3 = 0.0;
  if (x.empty()) return;
  // Tetrahedra from a node of the surface rather than the origin (no cancellation for a cell
  // far from the origin): (x0 - o) . ((x1 - o) x (x2 - o)) = (x0 - o) . n.
  const Vec3& o = x.front();
  for (std::size_t t = 0; t < n; ++t) {
    const Triangle& tri = triangles[t];
    const Vec3 nt = twice_area_normal(x[tri[0]], x[tri[1]], x[tri[2]]);
    const double n2 = nt.squaredNorm();
    g.normal[t] = nt;
    g.inv_normal_sq[t] = 1.0 / n2;
    g.area_um2[t] = 0.5 * std::sqrt(n2);
    g.total_area_um2 += g.area_um2[t];
    g.volume_um3 += (x[tri[0]] - o).dot(nt);
  }
  g.volume_um3 /= 6.0;
}

}  // namespace cytosol
