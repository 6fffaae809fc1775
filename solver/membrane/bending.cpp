#include "solver/membrane/bending.hpp"

#include "solver/mesh/dihedral_angle.hpp"

namespace cytosol {

void add_bending_forces(const MembraneReference& ref, double k_b, std::span<const Vec3> x,
                        std::span<Vec3> f) {
  for (std::size_t i = 0; i < ref.edges.size(); ++i) {
    const EdgeWings& e = ref.edges[i];
    const DihedralGradient g = dihedral_angle_gradient(x[e.a], x[e.b], x[e.c], x[e.d]);
    const double c = -k_b * (g.theta - ref.theta0[i]);
    f[e.a] += c * g.d_theta[0];
    f[e.b] += c * g.d_theta[1];
    f[e.c] += c * g.d_theta[2];
    f[e.d] += c * g.d_theta[3];
  }
}

double bending_energy(const MembraneReference& ref, double k_b, std::span<const Vec3> x) {
  double sum = 0.0;
  for (std::size_t i = 0; i < ref.edges.size(); ++i) {
    const EdgeWings& e = ref.edges[i];
    const double d = dihedral_angle(x[e.a], x[e.b], x[e.c], x[e.d]) - ref.theta0[i];
    sum += 0.5 * k_b * d * d;
  }
  return sum;
}

}  // namespace cytosol
