#pragma once
// The fluid's side of the IB-DC friction. A lattice node of mass rho a^3 is pulled towards
// the points around it with the friction sum_i w_i gamma_i (w_i its trilinear weight in
// point i's stencil). In a dense suspension that sum outgrows the point's own gamma many
// times over (15 DPs of r_h = 0.2 um per node at phi = 0.5), and the explicit exchange
// overshoots long before gamma dt / m of any one point reaches 1. Gershgorin on the coupled
// friction matrix gives the node's relaxation rate sum_i w_i gamma_i / (rho a^3).
#include <span>

#include "solver/core/domain.hpp"
#include "solver/core/points.hpp"
#include "solver/fluid/box.hpp"
#include "solver/units/units.hpp"

namespace cytosol {

struct FrictionSet {
  const PointSet* points;
  double gamma_pg_us;
};

// The largest sum_i w_i gamma_i over the lattice's nodes, pg/us.
double max_node_friction_pg_us(const Box& box, const Domain& domain, const LatticeUnits& units,
                               std::span<const FrictionSet> sets);

// dt < rho a^3 / max_node_friction, as the points' own bound m / gamma.
double fluid_side_dt_bound_us(const Box& box, const Domain& domain, const LatticeUnits& units,
                              std::span<const FrictionSet> sets);

}  // namespace cytosol
