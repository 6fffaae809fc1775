#pragma once
// The IB-DC friction of a point exchanged implicitly, for point sets so dense that the
// explicit exchange overshoots on the fluid's side (fluid_side_bound.hpp: 15 DPs of
// r_h = 0.2 um per node at phi = 0.5 load a node of 1 pg with 68 pg/us under Stokes'
// friction, 3.4 per step of 0.05 us). Over such a step the point and the fluid around it
// lock together. The friction alone relaxes their gap v - u as exp(-lambda) per step,
//   lambda = dt (gamma / m + K / m_node),
// K the heaviest friction load sum_i w_i gamma_i among the nodes of the point's stencil,
// over every coupled point (the fluid's mass as the point sees it, shared with every point
// that loads the same nodes). The force gamma_eff (u - v) that closes the gap by exactly
// that much in one step is
//   gamma_eff = gamma (1 - exp(-lambda)) / lambda:
// gamma for lambda << 1, gamma / lambda once the pair locks. For one point on one node it
// is the pair's exact solution. For any load, no node and no point is pushed past its gap
// (a node of load K closes at most 1 - exp(-dt K / m_node) of it), at any gamma and dt.
// Momentum is exchanged exactly as in the explicit form: -F spread with the point's weights.
#include <cmath>
#include <cstdint>
#include <vector>

#include "solver/fluid/box.hpp"
#include "solver/fluid/point_stencils.hpp"

namespace cytosol {

// sum_i w_i gamma_i per lattice node, pg/us.
class NodeLoad {
 public:
  void clear(const Box& box);
  // Slab by slab as the fluid spreads (PointStencils::for_each_by_slab): the sums come
  // out the same for any thread count.
  void add(const Box& box, const PointStencils& at, double gamma_pg_us, bool threads);
  // The heaviest load among the nodes the stencil weighs (weight > 0).
  double heaviest(const Box& box, const PointStencil& s) const;
  // The heaviest load of any node (fluid_side_bound.hpp's explicit bound).
  double heaviest() const;

 private:
  std::vector<double> load_;
};

inline double implicit_gamma(double gamma_pg_us, double dt_us, double mass_pg, double load_pg_us,
                             double node_mass_pg) {
  const double lambda = dt_us * (gamma_pg_us / mass_pg + load_pg_us / node_mass_pg);
  return lambda > 0.0 ? gamma_pg_us * -std::expm1(-lambda) / lambda : gamma_pg_us;
}

}  // namespace cytosol
