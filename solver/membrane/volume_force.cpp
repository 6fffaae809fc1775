#include "solver/membrane/volume_force.hpp"

namespace cytosol {

double volume_energy(const MembraneReference& ref, double k_v, double volume_um3) {
  const double dv = volume_um3 - ref.V0_um3;
  return 0.5 * k_v * dv * dv / ref.V0_um3;
}

}  // namespace cytosol
