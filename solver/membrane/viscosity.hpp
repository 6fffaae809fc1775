#pragma once
// Membrane viscosity on edges (beyond the paper; Section 7.1 asks for it), OIF's
//   F_B = k_visc [(x_B - x_C) . (v_C - v_B)] / L^2 (x_B - x_C),  F_C = -F_B:
// a damper along each edge. It dissipates (sum f.v = -k_visc sum over edges of
// (e_hat . (v_B - v_C))^2 <= 0),
// conserves momentum and vanishes under rigid motion.
#include "solver/core/vec.hpp"

namespace cytosol {

// F_B (nN) of one edge with bc = x_B - x_C (um), k_visc in nN us/um, velocities in um/us.
inline Vec3 viscous_force_on_b(const Vec3& bc, const Vec3& v_b, const Vec3& v_c, double k_visc) {
  return (k_visc * bc.dot(v_c - v_b) / bc.squaredNorm()) * bc;
}

}  // namespace cytosol
