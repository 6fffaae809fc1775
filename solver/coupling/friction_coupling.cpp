#include "solver/coupling/friction_coupling.hpp"

#include <limits>

#include "solver/coupling/fluid_side_bound.hpp"
#include "solver/scene/world.hpp"

namespace cytosol {

void FrictionCoupling::couple(std::size_t set, double gamma_fg_us) { coupled_.push_back({set, gamma_fg_us}); }

void FrictionCoupling::add_forces(World& w) {
  const double f_to_lb = units_.force_to_lattice(1.0);
  const double u_from_lb = units_.velocity_from_lattice(1.0);
  for (const auto& c : coupled_) {
    PointSet& p = w.points[c.set];
    const std::int64_t n = static_cast<std::int64_t>(p.size());
    x_lb_.resize(n);
    u_lb_.resize(n);
    f_lb_.resize(n);
    const bool threads = n >= threaded_points;
#pragma omp parallel for schedule(static) if (threads)
    for (std::int64_t i = 0; i < n; ++i) x_lb_[i] = units_.position_to_lattice(w.domain.fold(p.x[i]));
    // One stencil per point for both directions: the momentum exchange is exact.
    fluid_.locate(x_lb_, stencils_);
    fluid_.interpolate_velocity(stencils_, u_lb_);
#pragma omp parallel for schedule(static) if (threads)
    for (std::int64_t i = 0; i < n; ++i) {
      const Vec3 F = -c.gamma * (p.v[i] - u_from_lb * u_lb_[i]);
      p.f[i] += F;
      f_lb_[i] = -f_to_lb * F;
    }
    fluid_.spread_force(stencils_, f_lb_);
  }
}

double FrictionCoupling::dt_bound_us(const World& w) const {
  double bound = std::numeric_limits<double>::infinity();
  std::vector<FrictionSet> sets;
  for (const auto& c : coupled_) {
    bound = std::min(bound, w.points[c.set].mass_fg / c.gamma);
    sets.push_back({&w.points[c.set], c.gamma});
  }
  return std::min(bound, fluid_side_dt_bound_us(Box(fluid_.params()), w.domain, units_, sets));
}

}  // namespace cytosol
