#pragma once
// The second-order equilibrium of D3Q19,
//   f_q^eq = w_q rho (1 + 3 c.u + 9/2 (c.u)^2 - 3/2 u.u),
// written as its deviation from the rest weights w_q (the form the lattice
// stores, see lb_fluid.hpp).
#include "solver/fluid/d3q19.hpp"

namespace cytosol {

template <class T>
T equilibrium_deviation(int q, T rho, T ux, T uy, T uz) {
  using namespace d3q19;
  const T cu = T(c[q][0]) * ux + T(c[q][1]) * uy + T(c[q][2]) * uz;
  const T usq = ux * ux + uy * uy + uz * uz;
  return T(w[q]) * ((rho - T(1)) + rho * (T(3) * cu + T(4.5) * cu * cu - T(1.5) * usq));
}

inline double equilibrium(int q, double rho, double ux, double uy, double uz) {
  return d3q19::w[q] + equilibrium_deviation(q, rho, ux, uy, uz);
}

}  // namespace cytosol
