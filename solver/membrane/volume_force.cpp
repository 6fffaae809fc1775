#include "solver/membrane/volume_force.hpp"

#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {

void add_volume_forces(const MembraneReference& ref, double k_v, double volume_um3,
                       std::span<const Vec3> x, std::span<Vec3> f) {
  // A_T n_in = -(1/2) (x1 - x0) x (x2 - x0) for an outward triangle.
  const double c = -k_v * (volume_um3 - ref.V0_um3) / ref.V0_um3 / 6.0;
  for (const Triangle& t : ref.triangles) {
    const Vec3 push = c * twice_area_normal(x[t[0]], x[t[1]], x[t[2]]);
    f[t[0]] += push;
    f[t[1]] += push;
    f[t[2]] += push;
  }
}

double volume_energy(const MembraneReference& ref, double k_v, double volume_um3) {
  const double dv = volume_um3 - ref.V0_um3;
  return 0.5 * k_v * dv * dv / ref.V0_um3;
}

}  // namespace cytosol
