#include "solver/membrane/bending.hpp"

#include "solver/mesh/dihedral_angle.hpp"

namespace cytosol {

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
