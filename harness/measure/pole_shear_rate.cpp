#include "harness/measure/pole_shear_rate.hpp"

#include <stdexcept>
#include <vector>

#include "harness/measure/line_fit.hpp"

namespace cytosol::harness {

double pole_shear_rate_per_us(const Fluid& fluid, const LatticeUnits& units, const Vec3& centre_um,
                              double radius_um, double from_um, double to_um) {
  if (!(from_um >= 0.0 && to_um > from_um))
    throw std::invalid_argument("pole_shear_rate: the window needs 0 <= from_um < to_um");
  std::vector<double> s;
  for (double d = from_um; d <= to_um + 1e-9; d += 0.5 * units.agrid_um) s.push_back(d);
  if (s.size() < 2) throw std::invalid_argument("pole_shear_rate: the window holds one sample");
  const Vec3 poles[] = {Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
  std::vector<Vec3> x_lb, u_lb(s.size());
  double slope = 0;
  for (const Vec3& n : poles) {
    x_lb.clear();
    for (double d : s) x_lb.push_back(units.position_to_lattice(centre_um + (radius_um + d) * n));
    fluid.interpolate_velocity(x_lb, u_lb);
    std::vector<double> ux;
    for (const Vec3& u : u_lb) ux.push_back(units.velocity_from_lattice(u.x()));
    slope += fit_line(s, ux).slope / 4.0;
  }
  return -slope;
}

}  // namespace cytosol::harness
