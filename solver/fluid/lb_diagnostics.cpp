// The health watchdog, over the populations and the fields of the last step.
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "solver/fluid/lb_fluid.hpp"

namespace cytosol {
namespace {
// Lattice Mach number |u| / cs past which the second-order equilibrium is unreliable.
constexpr double max_mach = 0.3;
}  // namespace

template <class T>
typename LbFluid<T>::Fault LbFluid<T>::fault(std::int64_t node, double rho, const Vec3& u) const {
  const std::int64_t site = box_.site_of(node);
  for (int q = 0; q < d3q19::Q; ++q)
    if (!std::isfinite(population(q)[site])) return Fault::population;
  if (!(std::isfinite(rho) && rho > 0)) return Fault::density;
  return u.squaredNorm() <= max_mach * max_mach * d3q19::cs2 ? Fault::none : Fault::mach;
}

template <class T>
std::string LbFluid<T>::describe(Fault what, std::int64_t node, const NodeFields& at) const {
  std::ostringstream msg;
  msg.precision(6);
  msg << "fluid: ";
  if (what == Fault::population) {
    int q = 0;
    while (std::isfinite(population_value(q, node))) ++q;
    msg << "non-finite population f_" << q << " = " << population_value(q, node);
  } else if (what == Fault::density) {
    msg << "density rho = " << at.rho << " is not positive and finite";
  } else {
    msg << "Mach number |u|/cs = " << std::sqrt(at.u.squaredNorm() / d3q19::cs2) << " above "
        << max_mach;
  }
  const auto& n = box_.n();
  msg << " at node (" << node % n[0] << ", " << node / n[0] % n[1] << ", "
      << node / (std::int64_t{n[0]} * n[1]) << ")";
  return msg.str();
}

template <class T>
std::string LbFluid<T>::health() const {
  const int nx = box_.n()[0];
  std::int64_t first = std::numeric_limits<std::int64_t>::max();
#pragma omp parallel if (threaded()) reduction(min : first)
  {
    RowFields b(nx);
#pragma omp for schedule(static)
    for (int row = 0; row < box_.rows(); ++row) {
      if (box_.row_start(row) >= first) continue;
      row_fields(row, b);
      for (int x = 0; x < nx; ++x) {
        const Vec3 u(b.ux[x], b.uy[x], b.uz[x]);
        if (fault(box_.row_start(row) + x, b.rho[x], u) != Fault::none) {
          first = box_.row_start(row) + x;
          break;
        }
      }
    }
  }
  if (first == std::numeric_limits<std::int64_t>::max()) return {};
  const int x = int(first % nx), y = int(first / nx % box_.n()[1]),
            z = int(first / (std::int64_t{nx} * box_.n()[1]));
  const NodeFields at = fields(x, y, z);
  return describe(fault(first, at.rho, at.u), first, at);
}

template std::string LbFluid<double>::health() const;
template std::string LbFluid<float>::health() const;

}  // namespace cytosol
