#pragma once
// Parameters of the DP-membrane repulsion F*_soft (Section 4, Table A4): the soft sphere of
// soft_sphere.hpp between a DP and a membrane node, F*(d) = a* n* / d^(n*+1) for d < c*.
#include <algorithm>
#include <stdexcept>

#include "solver/particles/dpd.hpp"
#include "solver/particles/soft_sphere.hpp"

namespace cytosol::confinement {

// Which side of the membranes the DPs live on: inside their own cell (the cytosol of
// Sections 6.1, 6.2) or in the suspension around the cells (the dragged sphere of 5.2.2).
enum class Side { inner, outer };

struct ConfinementParams {
  double a_star = 0.02;    // nN um^(n*+1)
  double n_star = 1.5;     //
  double c_star_um = 0.4;  // c*_soft, the cutoff
  Side side = Side::inner;
  // Watchdog: a DP closer than this fraction of c* to a node feels F* > 30 F*(c*) (n* = 1.5):
  // the membrane is being pierced.
  double close_fraction = 0.25;
  // DPD dissipation between a DP and each node within c_dpd_um (node_dissipation.hpp), nN s/m:
  // beyond the paper, 0 (off) in every Table A4 set. c_dpd_um <= 0 takes c*.
  double gamma_dpd = 0.0;
  double c_dpd_um = 0.0;

  particles::SoftSphere force() const {
    return particles::SoftSphere({.a = a_star, .n = n_star, .cutoff_um = c_star_um});
  }
  particles::DpdDissipative dissipation() const {
    return particles::DpdDissipative(
        {.gamma_par = gamma_dpd, .gamma_perp = gamma_dpd, .cutoff_um = dpd_cutoff_um()});
  }
  double dpd_cutoff_um() const { return c_dpd_um > 0.0 ? c_dpd_um : c_star_um; }
  // The reach of every DP-node force: the node grids are binned at it.
  double reach_um() const {
    return gamma_dpd > 0.0 ? std::max(c_star_um, dpd_cutoff_um()) : c_star_um;
  }
};

// Table A4, inner: a* = 0.02, n* = 1.5, c* = 2 r_h.
inline ConfinementParams inner_confinement(double r_h_um) {
  if (!(r_h_um > 0.0)) throw std::invalid_argument("confinement: r_h_um must be > 0");
  return {.a_star = 0.02, .n_star = 1.5, .c_star_um = 2.0 * r_h_um, .side = Side::inner};
}

// Table A4, outer: a* = 0.128, n* = 1.5, c* = 1.25 r_h.
inline ConfinementParams outer_confinement(double r_h_um) {
  if (!(r_h_um > 0.0)) throw std::invalid_argument("confinement: r_h_um must be > 0");
  return {.a_star = 0.128, .n_star = 1.5, .c_star_um = 1.25 * r_h_um, .side = Side::outer};
}

}  // namespace cytosol::confinement
