#include "solver/coupling/fluid_side_bound.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "solver/fluid/stencil.hpp"

namespace cytosol {

double max_node_friction_fg_us(const Box& box, const Domain& domain, const LatticeUnits& units,
                               std::span<const FrictionSet> sets) {
  std::vector<double> friction(static_cast<std::size_t>(box.nodes()), 0.0);
  for (const FrictionSet& s : sets)
    for (const Vec3& x : s.points->x) {
      const Stencil st = trilinear_stencil(box, units.position_to_lattice(domain.fold(x)));
      for (int c = 0; c < 8; ++c) friction[st.node[c]] += st.weight[c] * s.gamma_fg_us;
    }
  return friction.empty() ? 0.0 : *std::max_element(friction.begin(), friction.end());
}

double fluid_side_dt_bound_us(const Box& box, const Domain& domain, const LatticeUnits& units,
                              std::span<const FrictionSet> sets) {
  const double f = max_node_friction_fg_us(box, domain, units, sets);
  return f > 0 ? units.mass_fg() / f : std::numeric_limits<double>::infinity();
}

}  // namespace cytosol
