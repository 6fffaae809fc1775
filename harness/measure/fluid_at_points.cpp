#include "harness/measure/fluid_at_points.hpp"

#include <vector>

namespace cytosol::harness {

double mean_fluid_velocity_x(const Fluid& fluid, const LatticeUnits& units,
                             std::span<const Vec3> x_um) {
  if (x_um.empty()) return 0.0;
  std::vector<Vec3> x_lb, u_lb(x_um.size());
  x_lb.reserve(x_um.size());
  for (const Vec3& x : x_um) x_lb.push_back(units.position_to_lattice(x));
  fluid.interpolate_velocity(x_lb, u_lb);
  double u = 0;
  for (const Vec3& ui : u_lb) u += units.velocity_from_lattice(ui.x());
  return u / double(x_um.size());
}

}  // namespace cytosol::harness
