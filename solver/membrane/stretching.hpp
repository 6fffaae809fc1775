#pragma once
// OIF stretching, one bond per edge B-C with L = |x_B - x_C|, lambda = L / r0:
//   F_B = -[k_slin + k_s kappa(lambda)] (L - r0) (x_B - x_C) / L,  F_C = -F_B,
//   kappa(lambda) = (lambda^0.5 + lambda^-2.5) / (lambda + lambda^-3), kappa(1) = 1,
// the neo-Hookean-like factor of OIF (no division by r0). It is the gradient of
//   U = k_slin (L - r0)^2 / 2 + k_s int_r0^L kappa(l / r0) (l - r0) dl.
// Inline: the force sits in the membrane's loop over the edges (edge_forces.hpp).
#include <cmath>
#include <span>

#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

// The header's kappa times lambda^3 / lambda^3: one division instead of three.
inline double oif_kappa(double lambda) {
  const double l3 = lambda * lambda * lambda;
  return std::sqrt(lambda) * (l3 + 1.0) / (l3 * lambda + 1.0);
}

// Energy of one bond (nN um = 1e-15 J); the kappa integral by Gauss-Legendre quadrature.
double stretching_bond_energy(double length_um, double r0_um, double k_s, double k_slin);

// F_B (nN) of one bond with bc = x_B - x_C (um) of length L. With kappa's numerator and
// denominator (oif_kappa) and L over one denominator: one division instead of five, which
// were the critical path of the membrane's loop over the edges (perf).
inline Vec3 stretching_force_on_b(const Vec3& bc, double length_um, double r0_um, double k_s,
                                  double k_slin) {
  const double lambda = length_um / r0_um;
  const double l3 = lambda * lambda * lambda, denominator = l3 * lambda + 1.0;
  const double stiffness = k_slin * denominator + k_s * std::sqrt(lambda) * (l3 + 1.0);
  return (-stiffness * (length_um - r0_um) / (length_um * denominator)) * bc;
}

double stretching_energy(const MembraneReference& ref, double k_s, double k_slin,
                         std::span<const Vec3> x);

}  // namespace cytosol
