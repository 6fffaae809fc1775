#include "solver/membrane/cell_geometry.hpp"

#include "solver/mesh/measures.hpp"

namespace cytosol {

void measure_cell(std::span<const Vec3> x, std::span<const Triangle> triangles, CellGeometry& g) {
  const std::size_t n = triangles.size();
  g.normal.resize(n);
  g.inv_normal_sq.resize(n);
  g.area_um2.resize(n);
  const AreaVolume av =
      area_and_volume(x, triangles, [&](std::size_t t, const Vec3& normal, double area_um2) {
        g.normal[t] = normal;
        g.inv_normal_sq[t] = 1.0 / normal.squaredNorm();
        g.area_um2[t] = area_um2;
      });
  g.total_area_um2 = av.area_um2;
  g.volume_um3 = av.volume_um3;
}

}  // namespace cytosol
