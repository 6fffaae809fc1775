#pragma once
// How stiff is a cell, for the explicit time step bound.
//
// At the relaxed state every term's force Jacobian K = -dF/dx is bounded by
// block Gershgorin: the spectral radius of K is at most max over nodes i of
// sum_j ||K_ij|| (3x3 blocks, 2-norm), and the row sums of the terms add.
//   stretching: k_s + k_slin per edge (kappa(1) = 1): 2 (k_s + k_slin) per incident edge
//   bending:    K = k_b g g^T per edge, g = grad theta: k_b |g_i| sum_j |g_j|
//   local area: K_ij = k_al m_i grad_j(A)^T / sum |m|^2 per triangle
//   global area, volume: rank one over the cell, K_ij = (k_ag / S0) u_i grad_j(S)^T with
//               u_i = sum_T A_T m_i / sum |m|^2, and K_ij = (k_v / V0) grad_i(V) grad_j(V)^T
// Membrane viscosity gives the damping matrix C = -dF/dv, 2 k_visc per incident edge.
//
// Velocity Verlet (the scene's integrator, forces from v(t + dt/2)) is stable for
// an oscillator of stiffness k and mass m when dt < 2 sqrt(m / k), and for a
// damper c when dt < 2 m / c; the bound is the smaller of the two. Stretching
// softens with strain (kappa < 1 away from lambda = 1), so the relaxed state is
// the stiff one. Measured (undamped Verlet, no fluid): the true critical step is
// 1.3x this bound for the paper's sphere and RBC. The non-gradient local and
// global area terms make -dF/dx non-symmetric; alone (without fluid friction)
// they can feed a slow oscillatory growth at any dt, which no step bound cures.
#include "solver/membrane/membrane_params.hpp"
#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

struct StiffnessBound {
  double stiffness_nN_um = 0.0;   // bound on the spectral radius of -dF/dx
  double damping_nN_us_um = 0.0;  // bound on the spectral radius of -dF/dv
};

StiffnessBound stiffness_bound(const MembraneReference& ref, const MembraneParams& p);

// min(2 sqrt(m / k), 2 m / c); infinite when both vanish.
double explicit_dt_bound_us(const StiffnessBound& bound, double mass_pg);

}  // namespace cytosol
