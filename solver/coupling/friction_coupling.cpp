#include "solver/coupling/friction_coupling.hpp"

#include <limits>

#include "solver/scene/world.hpp"

namespace cytosol {

void FrictionCoupling::couple(std::size_t set, double gamma_fg_us) { coupled_.push_back({set, gamma_fg_us}); }

void FrictionCoupling::add_forces(World& w) {
  const double f_to_lb = units_.force_to_lattice(1.0);
  const double u_from_lb = units_.velocity_from_lattice(1.0);
  for (const auto& c : coupled_) {
    PointSet& p = w.points[c.set];
    const std::size_t n = p.size();
    x_lb_.resize(n);
    u_lb_.resize(n);
    f_lb_.resize(n);
    for (std::size_t i = 0; i < n; ++i) x_lb_[i] = units_.position_to_lattice(w.domain.fold(p.x[i]));
    fluid_.interpolate_velocity(x_lb_, u_lb_);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 F = -c.gamma * (p.v[i] - u_from_lb * u_lb_[i]);
      p.f[i] += F;
      f_lb_[i] = -f_to_lb * F;
    }
    fluid_.spread_force(x_lb_, f_lb_);
  }
}

double FrictionCoupling::dt_bound_us(const World& w) const {
  double bound = std::numeric_limits<double>::infinity();
  for (const auto& c : coupled_) bound = std::min(bound, w.points[c.set].mass_fg / c.gamma);
  return bound;
}

}  // namespace cytosol
