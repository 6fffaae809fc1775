#include "solver/coupling/friction_coupling.hpp"

#include <limits>

#include "solver/coupling/fluid_side_bound.hpp"
#include "solver/scene/world.hpp"

namespace cytosol {

void FrictionCoupling::couple(std::size_t set, double gamma_pg_us, bool implicit) {
  coupled_.push_back({set, gamma_pg_us, implicit});
  stencils_.resize(coupled_.size());
}

void FrictionCoupling::add_forces(World& w) {
  const double f_to_lb = units_.force_to_lattice(1.0);
  const double u_from_lb = units_.velocity_from_lattice(1.0);
  // One stencil per point for both directions: the momentum exchange is exact.
  bool implicit = false;
  for (std::size_t s = 0; s < coupled_.size(); ++s) {
    const PointSet& p = w.points[coupled_[s].set];
    const std::int64_t n = static_cast<std::int64_t>(p.size());
    x_lb_.resize(n);
#pragma omp parallel for schedule(static) if (n >= threaded_points)
    for (std::int64_t i = 0; i < n; ++i)
      x_lb_[i] = units_.position_to_lattice(w.domain.fold(p.x[i]));
    fluid_.locate(x_lb_, stencils_[s]);
    implicit |= coupled_[s].implicit;
  }
  if (implicit) {
    load_.clear(box_);
    for (std::size_t s = 0; s < coupled_.size(); ++s)
      load_.add(box_, stencils_[s], coupled_[s].gamma, stencils_[s].size() >= threaded_points);
  }
  for (std::size_t s = 0; s < coupled_.size(); ++s) {
    const Coupled& c = coupled_[s];
    const PointStencils& at = stencils_[s];
    PointSet& p = w.points[c.set];
    const std::int64_t n = static_cast<std::int64_t>(p.size());
    u_lb_.resize(n);
    f_lb_.resize(n);
    gamma_.resize(c.implicit ? n : 0);
#pragma omp parallel for schedule(static) if (n >= threaded_points)
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(gamma_.size()); ++k)
      gamma_[at.point(k)] = implicit_gamma(c.gamma, w.dt_us, p.mass_pg,
                                           load_.heaviest(box_, at.stencil(k)), units_.mass_pg());
    fluid_.interpolate_velocity(at, u_lb_);
#pragma omp parallel for schedule(static) if (n >= threaded_points)
    for (std::int64_t i = 0; i < n; ++i) {
      const Vec3 F = -(c.implicit ? gamma_[i] : c.gamma) * (p.v[i] - u_from_lb * u_lb_[i]);
      p.f[i] += F;
      f_lb_[i] = -f_to_lb * F;
    }
    fluid_.spread_force(at, f_lb_);
  }
}

double FrictionCoupling::dt_bound_us(const World& w) const {
  double bound = std::numeric_limits<double>::infinity();
  std::vector<FrictionSet> sets;
  for (const auto& c : coupled_) {
    if (c.implicit) continue;
    bound = std::min(bound, w.points[c.set].mass_pg / c.gamma);
    sets.push_back({&w.points[c.set], c.gamma});
  }
  return std::min(bound, fluid_side_dt_bound_us(Box(fluid_.params()), w.domain, units_, sets));
}

}  // namespace cytosol
