// The point-set side of the Fluid contract that every lattice shares.
#include "solver/fluid/fluid.hpp"
#include "solver/fluid/stencil.hpp"

namespace cytosol {

void Fluid::locate(std::span<const Vec3> x, PointStencils& out) const {
  locate_points(Box(params()), x, out);
}

void Fluid::interpolate_velocity(std::span<const Vec3> x, std::span<Vec3> u) const {
  PointStencils at;
  locate(x, at);
  interpolate_velocity(at, u);
}

void Fluid::spread_force(std::span<const Vec3> x, std::span<const Vec3> F) {
  PointStencils at;
  locate(x, at);
  spread_force(at, F);
}

}  // namespace cytosol
