#pragma once
// The group's rule for the IB-DC friction of a mesh (Busik, Slavik, Cimrak 2018;
// PyOIF's suggest_LBgamma): the bare friction per node that makes a mesh of N
// nodes and surface S move with the fluid like the object it represents.
//   gamma = (393 / N) sqrt(S / 201.06) [0.868 (nu - 1.5) + 1.644 (rho - 1.025) + 1.82]
// nu kinematic viscosity (um^2/us) and rho density (pg/um^3) in simulation units.
#include <cmath>

namespace cytosol {

inline double busik2018_gamma(int nodes, double area_um2, double nu_um2_us, double rho_pg_um3) {
  return (393.0 / nodes) * std::sqrt(area_um2 / 201.06) *
         (0.868 * (nu_um2_us - 1.5) + 1.644 * (rho_pg_um3 - 1.025) + 1.82);
}

}  // namespace cytosol
