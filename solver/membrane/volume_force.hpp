#pragma once
// OIF volume term: each vertex of triangle T gets
//   (1/3) k_v (V - V0) / V0 A_T n_in,   n_in the unit normal into the cell.
// ESPResSo's object-in-fluid code counts it among the non-gradient terms, but on a closed
// surface (1/3) sum_{T at i} A_T n_T is exactly dV/dx_i, so the force is
// -grad of E_v = k_v (V - V0)^2 / (2 V0) (tested by finite differences).
// Summed over a closed surface, sum A_T n_T = 0 and sum h_T x A_T n_T = 0:
// no net force or torque.
#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

// The force on each vertex of a triangle per unit of its twice-area outward normal
// (A_T n_in = -(1/2) (x1 - x0) x (x2 - x0)), k_v in nN/um^2, V the cell's current volume;
// the triangles' pass applies it (area_forces.hpp).
inline double volume_force_per_normal(const MembraneReference& ref, double k_v, double volume_um3) {
  return -k_v * (volume_um3 - ref.V0_um3) / ref.V0_um3 / 6.0;
}

// E_v = k_v (V - V0)^2 / (2 V0), nN um.
double volume_energy(const MembraneReference& ref, double k_v, double volume_um3);

}  // namespace cytosol
