#include "harness/measure/suspension_near_sphere.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace cytosol::harness {

double dp_lag_near_sphere(const Fluid& fluid, const LatticeUnits& units, const PointSet& dps,
                          const Vec3& centre_um, double radius_um, double shell_um) {
  std::vector<Vec3> x_lb;
  double v_sum = 0;
  for (std::size_t i = 0; i < dps.size(); ++i) {
    const double s = (dps.x[i] - centre_um).norm() - radius_um;
    if (s < 0 || s >= shell_um) continue;
    x_lb.push_back(units.position_to_lattice(dps.x[i]));
    v_sum += dps.v[i].x();
  }
  std::vector<Vec3> u_lb(x_lb.size());
  fluid.interpolate_velocity(x_lb, u_lb);
  double u_sum = 0;
  for (const Vec3& u : u_lb) u_sum += units.velocity_from_lattice(u.x());
  if (u_sum == 0) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - v_sum / u_sum;
}

std::vector<double> dp_density_near_sphere(const PointSet& dps, const Vec3& centre_um,
                                           double radius_um, double dr_um, int bins,
                                           double n_mean_per_um3) {
  if (!(dr_um > 0) || bins < 1 || !(n_mean_per_um3 > 0))
    throw std::invalid_argument(
        "dp_density_near_sphere: needs dr_um > 0, bins >= 1 and n_mean_per_um3 > 0");
  std::vector<double> count(bins, 0.0);
  for (const Vec3& x : dps.x) {
    const double s = (x - centre_um).norm() - radius_um;
    if (s >= 0 && s < bins * dr_um) count[std::min(bins - 1, static_cast<int>(s / dr_um))] += 1;
  }
  for (int i = 0; i < bins; ++i) {
    const double r0 = radius_um + i * dr_um, r1 = r0 + dr_um;
    count[i] /= 4.0 / 3.0 * std::numbers::pi * (r1 * r1 * r1 - r0 * r0 * r0) * n_mean_per_um3;
  }
  return count;
}

}  // namespace cytosol::harness
