#include "solver/coupling/fluid_side_bound.hpp"

#include <limits>
#include <vector>

#include "solver/coupling/implicit_friction.hpp"
#include "solver/fluid/stencil.hpp"

namespace cytosol {

double max_node_friction_pg_us(const Box& box, const Domain& domain, const LatticeUnits& units,
                               std::span<const FrictionSet> sets) {
  NodeLoad load;  // the same sums the implicit exchange reads
  load.clear(box);
  std::vector<Vec3> x;
  PointStencils at;
  for (const FrictionSet& s : sets) {
    x.clear();
    for (const Vec3& xi : s.points->x) x.push_back(units.position_to_lattice(domain.fold(xi)));
    locate_points(box, x, at);
    load.add(box, at, s.gamma_pg_us, false);
  }
  return load.heaviest();
}

double fluid_side_dt_bound_us(const Box& box, const Domain& domain, const LatticeUnits& units,
                              std::span<const FrictionSet> sets) {
  const double f = max_node_friction_pg_us(box, domain, units, sets);
  return f > 0 ? units.mass_pg() / f : std::numeric_limits<double>::infinity();
}

}  // namespace cytosol
