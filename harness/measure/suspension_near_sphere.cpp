#include "harness/measure/suspension_near_sphere.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "harness/measure/fluid_at_points.hpp"
#include "solver/core/ball.hpp"

namespace cytosol::harness {

double dp_lag_near_sphere(const Fluid& fluid, const LatticeUnits& units, const PointSet& dps,
                          const Vec3& centre_um, double radius_um, double shell_um) {
  std::vector<Vec3> x_um;
  double v_sum = 0;
  for (std::size_t i = 0; i < dps.size(); ++i) {
    const double s = (dps.x[i] - centre_um).norm() - radius_um;
    if (s < 0 || s >= shell_um) continue;
    x_um.push_back(dps.x[i]);
    v_sum += dps.v[i].x();
  }
  const double u_sum = mean_fluid_velocity_x(fluid, units, x_um) * double(x_um.size());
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
    const double r0 = radius_um + i * dr_um;
    count[i] /= (ball_volume(r0 + dr_um) - ball_volume(r0)) * n_mean_per_um3;
  }
  return count;
}

}  // namespace cytosol::harness
