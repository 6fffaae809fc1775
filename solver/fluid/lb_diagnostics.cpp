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
std::string LbFluid<T>::health() const {
  const T* rho = arrays_[rho_array];
  const T *ux = arrays_[u_array], *uy = arrays_[u_array + 1], *uz = arrays_[u_array + 2];
  const double max_u2 = max_mach * max_mach * d3q19::cs2;
  auto bad = [&](std::int64_t n) {
    bool finite = std::isfinite(rho[n]) && rho[n] > 0;
    for (int q = 0; q < d3q19::Q; ++q) finite = finite && std::isfinite(population(q)[n]);
    return !finite || !(double(ux[n]) * ux[n] + double(uy[n]) * uy[n] + double(uz[n]) * uz[n] <= max_u2);
  };
  std::int64_t first = std::numeric_limits<std::int64_t>::max();
#pragma omp parallel for schedule(static) if (threaded()) reduction(min : first)
  for (std::int64_t n = 0; n < box_.nodes(); ++n)
    if (n < first && bad(n)) first = n;
  if (first == std::numeric_limits<std::int64_t>::max()) return {};

  const auto& size = box_.n();
  std::ostringstream msg;
  msg.precision(6);
  for (int q = 0; q < d3q19::Q && msg.tellp() == 0; ++q)
    if (!std::isfinite(population_value(q, first)))
      msg << "fluid: non-finite population f_" << q << " = " << population_value(q, first);
  if (msg.tellp() == 0 && !(std::isfinite(rho[first]) && rho[first] > 0))
    msg << "fluid: density rho = " << rho[first] << " is not positive and finite";
  if (msg.tellp() == 0) {
    const double u = std::sqrt(double(ux[first]) * ux[first] + double(uy[first]) * uy[first] +
                               double(uz[first]) * uz[first]);
    msg << "fluid: Mach number |u|/cs = " << u / std::sqrt(d3q19::cs2) << " above " << max_mach;
  }
  msg << " at node (" << first % size[0] << ", " << first / size[0] % size[1] << ", "
      << first / (std::int64_t{size[0]} * size[1]) << ")";
  return msg.str();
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
