#pragma once
// OIF bending, one bond per edge B-C with wings A and D: the dihedral angle
// theta (flat = pi) against theta0, force exactly -grad of
//   E = (k_b / 2) (theta - theta0)^2   (no division by theta0).
#include <span>

#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

// Adds the forces (nN) on A, B, C, D of every edge to f; k_b in nN um.
void add_bending_forces(const MembraneReference& ref, double k_b, std::span<const Vec3> x,
                        std::span<Vec3> f);

double bending_energy(const MembraneReference& ref, double k_b, std::span<const Vec3> x);

}  // namespace cytosol
