#pragma once
// Estimators of the mirrored Couette viscometer (Section 5.2.1).
//
// Why eta = sigma h / (2 u_mid): the forced layer injects x-momentum at a rate
// sigma per unit area. At steady state no force acts elsewhere, so the shear
// stress is uniform in each half and, by the mirror symmetry, each wall takes
// half the injected momentum: eta du/dz = sigma / 2. With u = 0 at the walls
// the profile is linear and reaches u_mid = sigma h / (2 eta) at the forced
// layer, h = H / 2 from each wall. The shear rate is u_mid / h, as the paper
// defines it (u / h).
//
// The forced layer has a thickness t (one node: agrid; DPs: the forced slab):
// inside it the stress falls linearly from sigma/2 to -sigma/2, so the profile
// is rounded there and u_mid = sigma (h - t/4) / (2 eta). Without this the
// empty channel reads eta high by t / (4 h), 2.4% at H = 21 agrid.
#include <vector>

#include "solver/fluid/fluid.hpp"

namespace cytosol::harness {

constexpr double kPa_per_sim_stress = 1e3;  // 1 nN/um^2 = 1000 Pa

inline double couette_viscosity(double sigma, double h, double u_mid, double layer_thickness) {
  return sigma * (h - 0.25 * layer_thickness) / (2.0 * u_mid);
}
// From the slope of the linear part of the profile, where the shear stress is sigma / 2.
inline double couette_viscosity_from_slope(double sigma, double slope) {
  return sigma / (2.0 * slope);
}

// Mean x-velocity of each node layer normal to z (lattice units), index k.
std::vector<double> layer_mean_ux(const Fluid& fluid);

}  // namespace cytosol::harness
