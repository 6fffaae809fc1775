#pragma once
// OIF bending, one bond per edge B-C with wings A and D: the dihedral angle
// theta (flat = pi) against theta0, force exactly -grad of
//   E = (k_b / 2) (theta - theta0)^2   (no division by theta0).
#include <span>

#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

// The forces are -k_b (theta - theta0) d theta / d x on A, B, C, D (edge_forces.hpp); k_b in
// nN um.
double bending_energy(const MembraneReference& ref, double k_b, std::span<const Vec3> x);

}  // namespace cytosol
