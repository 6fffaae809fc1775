#pragma once
// Membrane viscosity on edges (beyond the paper; Section 7.1 asks for it), OIF's
//   F_B = k_visc [(x_B - x_C) . (v_C - v_B)] / L^2 (x_B - x_C),  F_C = -F_B:
// a damper along each edge. It dissipates (sum f.v = -k_visc sum over edges of
// (e_hat . (v_B - v_C))^2 <= 0),
// conserves momentum and vanishes under rigid motion.
#include <span>

#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

// k_visc in nN us/um; positions x (um), velocities v (um/us); adds to f (nN).
void add_viscous_forces(const MembraneReference& ref, double k_visc, std::span<const Vec3> x,
                        std::span<const Vec3> v, std::span<Vec3> f);

}  // namespace cytosol
