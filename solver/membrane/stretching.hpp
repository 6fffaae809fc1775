#pragma once
// OIF stretching, one bond per edge B-C with L = |x_B - x_C|, lambda = L / r0:
//   F_B = -[k_slin + k_s kappa(lambda)] (L - r0) (x_B - x_C) / L,  F_C = -F_B,
//   kappa(lambda) = (lambda^0.5 + lambda^-2.5) / (lambda + lambda^-3), kappa(1) = 1,
// the neo-Hookean-like factor of OIF (no division by r0). It is the gradient of
//   U = k_slin (L - r0)^2 / 2 + k_s int_r0^L kappa(l / r0) (l - r0) dl.
#include <span>

#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

double oif_kappa(double lambda);

// Energy of one bond (nN um = 1e-15 J); the kappa integral by Gauss-Legendre quadrature.
double stretching_bond_energy(double length_um, double r0_um, double k_s, double k_slin);

// Adds the forces (nN) of every edge of the cell at positions x (um) to f.
void add_stretching_forces(const MembraneReference& ref, double k_s, double k_slin,
                           std::span<const Vec3> x, std::span<Vec3> f);

double stretching_energy(const MembraneReference& ref, double k_s, double k_slin,
                         std::span<const Vec3> x);

}  // namespace cytosol
