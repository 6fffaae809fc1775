#include "solver/confinement/accessible_volume.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "solver/confinement/inside_mesh.hpp"
#include "solver/confinement/node_grid.hpp"

namespace cytosol::confinement {

double accessible_volume_um3(std::span<const Vec3> nodes, std::span<const Triangle> triangles,
                             double c_star_um, double spacing_um) {
  if (!(spacing_um > 0.0)) throw std::invalid_argument("accessible_volume: spacing_um must be > 0");
  if (!(c_star_um >= 0.0)) throw std::invalid_argument("accessible_volume: c_star_um must be >= 0");
  const InsideTest inside(nodes, triangles);
  NodeGrid grid;
  // NodeGrid needs a positive cutoff; any cell size finds no node within c* = 0.
  grid.build(nodes, c_star_um > 0.0 ? c_star_um : spacing_um);
  const Eigen::AlignedBox3d box = grid.box();
  int n[3];
  for (int k = 0; k < 3; ++k) n[k] = static_cast<int>(std::ceil(box.sizes()[k] / spacing_um));
  const double c2 = c_star_um * c_star_um;
  std::int64_t count = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : count)
  for (int iz = 0; iz < n[2]; ++iz)
    for (int iy = 0; iy < n[1]; ++iy)
      for (int ix = 0; ix < n[0]; ++ix) {
        const Vec3 p = box.min() + spacing_um * Vec3(ix + 0.5, iy + 0.5, iz + 0.5);
        bool free = true;
        grid.for_each_candidate(
            p, [&](std::uint32_t j) { free = free && (nodes[j] - p).squaredNorm() >= c2; });
        if (free && inside.inside(p)) ++count;
      }
  return static_cast<double>(count) * spacing_um * spacing_um * spacing_um;
}

}  // namespace cytosol::confinement
