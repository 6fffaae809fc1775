#include "solver/coupling/friction_coupling.hpp"

#include <limits>

#include "solver/coupling/fluid_side_bound.hpp"
#include "solver/fluid/stencil.hpp"
#include "solver/scene/world.hpp"

namespace cytosol {

void FrictionCoupling::couple(std::size_t set, double gamma_pg_us, bool implicit) {
  coupled_.push_back({set, gamma_pg_us, implicit});
  stencils_.resize(coupled_.size());
}

namespace {

// F = -gamma (v - u) on each point, -F in lattice units for the fluid, in the fluid's
// slab order (points in the caller's order: their v and f are fetched ahead).
class Friction final : public PointExchange {
 public:
  Friction(PointSet& p, double gamma, const NodeLoad* load, const Box& box, double dt_us,
           const LatticeUnits& units)
      : p_(p), gamma_(gamma), load_(load), box_(box), dt_us_(dt_us), units_(units) {}

  void forces(const PointStencils& at, std::size_t begin, std::span<const Vec3> u,
              std::span<Vec3> F) override {
    constexpr std::size_t ahead = 16;
    const double f_to_lb = units_.force_to_lattice(1.0);
    const double u_from_lb = units_.velocity_from_lattice(1.0);
    for (std::size_t j = 0; j < u.size(); ++j) {
      const std::size_t k = begin + j, i = at.point(k);
      if (k + ahead < at.size()) {
        __builtin_prefetch(&p_.v[at.point(k + ahead)]);
        __builtin_prefetch(&p_.f[at.point(k + ahead)], 1);
      }
      const double gamma =
          load_ == nullptr ? gamma_
                           : implicit_gamma(gamma_, dt_us_, p_.mass_pg,
                                            load_->heaviest(box_, at.stencil(k)), units_.mass_pg());
      const Vec3 f = -gamma * (p_.v[i] - u_from_lb * u[j]);
      p_.f[i] += f;
      F[j] = -f_to_lb * f;
    }
  }

 private:
  PointSet& p_;
  double gamma_;
  const NodeLoad* load_;  // null for the explicit exchange
  const Box& box_;
  double dt_us_;
  const LatticeUnits& units_;
};

}  // namespace

void FrictionCoupling::add_forces(World& w) {
  // One stencil per point for both directions: the momentum exchange is exact.
  bool implicit = false;
  for (std::size_t s = 0; s < coupled_.size(); ++s) {
    const PointSet& p = w.points[coupled_[s].set];
    const auto x_lb = [&](std::size_t i) {
      return units_.position_to_lattice(w.domain.fold(p.x[i]));
    };
    locate_points(box_, p.size(), x_lb, stencils_[s]);
    implicit |= coupled_[s].implicit;
  }
  if (implicit) {
    load_.clear(box_);
    for (std::size_t s = 0; s < coupled_.size(); ++s)
      load_.add(box_, stencils_[s], coupled_[s].gamma, stencils_[s].size() >= threaded_points);
  }
  for (std::size_t s = 0; s < coupled_.size(); ++s) {
    const Coupled& c = coupled_[s];
    Friction friction(w.points[c.set], c.gamma, c.implicit ? &load_ : nullptr, box_, w.dt_us,
                      units_);
    fluid_.exchange(stencils_[s], friction);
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
