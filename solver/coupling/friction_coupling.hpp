#pragma once
// Immersed boundary via dissipative coupling (IB-DC, Section 3): each coupled
// point feels F = -gamma (v - u(x)), u interpolated trilinearly from the fluid
// of the previous step; -F is spread back onto the same 8 nodes with the same
// weights, so the momentum the points gain the fluid loses, exactly.
// gamma is the bare friction (nN s/m = pg/us), as in ESPResSo's LB coupling. A set
// dense enough to overload the fluid's nodes exchanges it implicitly instead
// (implicit_friction.hpp).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/coupling/implicit_friction.hpp"
#include "solver/fluid/box.hpp"
#include "solver/fluid/fluid.hpp"
#include "solver/scene/effect.hpp"
#include "solver/units/units.hpp"

namespace cytosol {

class FrictionCoupling final : public Effect {
 public:
  FrictionCoupling(Fluid& fluid, const LatticeUnits& units)
      : fluid_(fluid), units_(units), box_(fluid.params()) {}
  // Couples world.points[set] with friction gamma_pg_us, exchanged explicitly or implicitly.
  void couple(std::size_t set, double gamma_pg_us, bool implicit = false);

  static constexpr std::string_view kName = "coupling";
  std::string_view name() const override { return kName; }
  void add_forces(World& w) override;
  // An explicit friction step relaxes v - u by gamma dt / m per step; it stays
  // monotone (no overshoot) for gamma dt / m < 1, the bound used here, for every
  // point (m its mass) and every fluid node (fluid_side_bound.hpp), over the
  // explicit sets: the implicit ones stay monotone at any step.
  double dt_bound_us(const World& w) const override;

 private:
  struct Coupled {
    std::size_t set;
    double gamma;
    bool implicit;
  };
  Fluid& fluid_;
  LatticeUnits units_;
  Box box_;
  std::vector<Coupled> coupled_;
  // Point sets of this size or more sum their node load on the threads.
  static constexpr std::size_t threaded_points = 4096;
  std::vector<PointStencils> stencils_;  // per coupled set
  NodeLoad load_;
};

}  // namespace cytosol
