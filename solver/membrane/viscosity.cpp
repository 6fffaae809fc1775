#include "solver/membrane/viscosity.hpp"

namespace cytosol {

void add_viscous_forces(const MembraneReference& ref, double k_visc, std::span<const Vec3> x,
                        std::span<const Vec3> v, std::span<Vec3> f) {
  for (const EdgeWings& e : ref.edges) {
    const Vec3 bc = x[e.b] - x[e.c];
    const Vec3 f_b = (k_visc * bc.dot(v[e.c] - v[e.b]) / bc.squaredNorm()) * bc;
    f[e.b] += f_b;
    f[e.c] -= f_b;
  }
}

}  // namespace cytosol
