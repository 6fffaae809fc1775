// Conservation sums, profiles and the health watchdog, all over the fields of the last step.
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
double LbFluid<T>::total_mass() const {
  const T* rho = arrays_[rho_array];
  double sum = 0;
#pragma omp parallel for schedule(static) if (threaded()) reduction(+ : sum)
  for (std::int64_t n = 0; n < box_.nodes(); ++n) sum += rho[n];
  return sum;
}

template <class T>
Vec3 LbFluid<T>::total_momentum() const {
  const T* rho = arrays_[rho_array];
  const T *ux = arrays_[u_array], *uy = arrays_[u_array + 1], *uz = arrays_[u_array + 2];
  double jx = 0, jy = 0, jz = 0;
#pragma omp parallel for schedule(static) if (threaded()) reduction(+ : jx, jy, jz)
  for (std::int64_t n = 0; n < box_.nodes(); ++n) {
    jx += double(rho[n]) * ux[n];
    jy += double(rho[n]) * uy[n];
    jz += double(rho[n]) * uz[n];
  }
  return {jx, jy, jz};
}

template <class T>
Vec3 LbFluid<T>::mean_velocity(int axis, int index) const {
  const auto& n = box_.n();
  if (axis < 0 || axis > 2 || index < 0 || index >= n[axis]) {
    std::ostringstream msg;
    msg << "fluid: no plane " << index << " normal to axis " << axis;
    throw std::out_of_range(msg.str());
  }
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  Vec3 sum = Vec3::Zero();
  int at[3];
  at[axis] = index;
  for (at[b] = 0; at[b] < n[b]; ++at[b])
    for (at[a] = 0; at[a] < n[a]; ++at[a]) {
      const std::int64_t node = box_.node(at[0], at[1], at[2]);
      for (int d = 0; d < 3; ++d) sum[d] += arrays_[u_array + d][node];
    }
  return sum / (double(n[a]) * n[b]);
}

template <class T>
typename LbFluid<T>::Fault LbFluid<T>::fault(std::int64_t node) const {
  const std::int64_t site = box_.site_of(node);
  for (int q = 0; q < d3q19::Q; ++q)
    if (!std::isfinite(population(q)[site])) return Fault::population;
  const T rho = arrays_[rho_array][node];
  if (!(std::isfinite(rho) && rho > 0)) return Fault::density;
  double u2 = 0;
  for (int a = 0; a < 3; ++a) u2 += double(arrays_[u_array + a][node]) * arrays_[u_array + a][node];
  return u2 <= max_mach * max_mach * d3q19::cs2 ? Fault::none : Fault::mach;
}

template <class T>
std::string LbFluid<T>::describe(Fault what, std::int64_t node) const {
  std::ostringstream msg;
  msg.precision(6);
  msg << "fluid: ";
  if (what == Fault::population) {
    int q = 0;
    while (std::isfinite(population_value(q, node))) ++q;
    msg << "non-finite population f_" << q << " = " << population_value(q, node);
  } else if (what == Fault::density) {
    msg << "density rho = " << arrays_[rho_array][node] << " is not positive and finite";
  } else {
    double u2 = 0;
    for (int a = 0; a < 3; ++a)
      u2 += double(arrays_[u_array + a][node]) * arrays_[u_array + a][node];
    msg << "Mach number |u|/cs = " << std::sqrt(u2 / d3q19::cs2) << " above " << max_mach;
  }
  const auto& n = box_.n();
  msg << " at node (" << node % n[0] << ", " << node / n[0] % n[1] << ", "
      << node / (std::int64_t{n[0]} * n[1]) << ")";
  return msg.str();
}

template <class T>
std::string LbFluid<T>::health() const {
  std::int64_t first = std::numeric_limits<std::int64_t>::max();
#pragma omp parallel for schedule(static) if (threaded()) reduction(min : first)
  for (std::int64_t n = 0; n < box_.nodes(); ++n)
    if (n < first && fault(n) != Fault::none) first = n;
  if (first == std::numeric_limits<std::int64_t>::max()) return {};
  return describe(fault(first), first);
}

template double LbFluid<double>::total_mass() const;
template double LbFluid<float>::total_mass() const;
template Vec3 LbFluid<double>::total_momentum() const;
template Vec3 LbFluid<float>::total_momentum() const;
template Vec3 LbFluid<double>::mean_velocity(int, int) const;
template Vec3 LbFluid<float>::mean_velocity(int, int) const;
template std::string LbFluid<double>::health() const;
template std::string LbFluid<float>::health() const;

}  // namespace cytosol
