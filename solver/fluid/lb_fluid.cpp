#include "solver/fluid/lb_fluid.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "solver/fluid/equilibrium.hpp"
#include "solver/fluid/stencil.hpp"

namespace cytosol {
namespace {

template <class T>
Relaxation<T> relaxation(const FluidParams& p) {
  // TRT: tau- follows from the magic parameter (tau+ - 1/2)(tau- - 1/2) = Lambda.
  const double tau_odd = p.collision == Collision::bgk ? p.tau : 0.5 + p.magic / (p.tau - 0.5);
  return {T(1.0 / p.tau), T(1.0 / tau_odd), {T(0), T(0), T(0)}};
}

}  // namespace

template <class T>
LbFluid<T>::LbFluid(const FluidParams& p)
    : params_(p),
      box_(p),
      rates_(relaxation<T>(p)),
      populations_(d3q19::Q, box_.sites()),
      arrays_(arrays, box_.nodes()),
      row_forced_(box_.rows(), 0),
      zero_row_(p.n[0], T(0)) {
  // First touch: the rows' pages land on the threads that sweep them (same schedule).
  // Ghost sites too (a sweep fills them before use), so a checkpoint never holds
  // uninitialised memory.
#pragma omp parallel for schedule(static) if (threaded())
  for (int row = 0; row < box_.rows(); ++row) {
    for (int a = force_array; a < arrays; ++a)
      for (std::int64_t n = box_.row_start(row); n < box_.row_start(row + 1); ++n)
        arrays_[a][n] = 0;
    for (int q = 0; q < d3q19::Q; ++q)
      std::fill(population(q) + box_.row_first_site(row),
                population(q) + box_.row_first_site(row + 1), T(0));
  }
  initialise(1.0, Vec3::Zero());
}

template <class T>
void LbFluid<T>::set_equilibrium(std::int64_t node, double rho, const Vec3& u) {
  const std::int64_t site = box_.site_of(node);
  for (int q = 0; q < d3q19::Q; ++q)
    population(slot(q))[site] = T(equilibrium_deviation(q, rho, u[0], u[1], u[2]));
  arrays_[rho_array][node] = T(rho);
  for (int a = 0; a < 3; ++a) arrays_[u_array + a][node] = T(u[a]);
}

template <class T>
void LbFluid<T>::initialise(double rho, const Vec3& u) {
#pragma omp parallel for schedule(static) if (threaded())
  for (int row = 0; row < box_.rows(); ++row)
    for (std::int64_t n = box_.row_start(row); n < box_.row_start(row + 1); ++n)
      set_equilibrium(n, rho, u);
  streamed_field_valid_ = false;
}

template <class T>
void LbFluid<T>::initialise_node(int i, int j, int k, double rho, const Vec3& u) {
  set_equilibrium(checked_node(i, j, k), rho, u);
  streamed_field_valid_ = false;
}

template <class T>
std::int64_t LbFluid<T>::checked_node(int i, int j, int k) const {
  const auto& n = box_.n();
  if (i < 0 || i >= n[0] || j < 0 || j >= n[1] || k < 0 || k >= n[2]) {
    std::ostringstream msg;
    msg << "fluid: node (" << i << ", " << j << ", " << k << ") outside the " << n[0] << "x" << n[1]
        << "x" << n[2] << " lattice";
    throw std::out_of_range(msg.str());
  }
  return box_.node(i, j, k);
}

template <class T>
void LbFluid<T>::set_body_force(const Vec3& f) {
  for (int a = 0; a < 3; ++a) rates_.body[a] = T(f[a]);
}

template <class T>
void LbFluid<T>::add_force(int i, int j, int k, const Vec3& f) {
  const std::int64_t node = checked_node(i, j, k);
  for (int a = 0; a < 3; ++a) arrays_[force_array + a][node] += T(f[a]);
  row_forced_[node / box_.n()[0]] = 1;
}

template <class T>
double LbFluid<T>::density(int i, int j, int k) const {
  return arrays_[rho_array][checked_node(i, j, k)];
}

template <class T>
Vec3 LbFluid<T>::velocity(int i, int j, int k) const {
  const std::int64_t node = checked_node(i, j, k);
  return {arrays_[u_array][node], arrays_[u_array + 1][node], arrays_[u_array + 2][node]};
}

namespace {
void require_same_size(std::size_t a, std::size_t b, const char* what) {
  if (a != b) {
    std::ostringstream msg;
    msg << "fluid: " << what << " got " << a << " positions and " << b << " vectors";
    throw std::invalid_argument(msg.str());
  }
}
}  // namespace

template <class T>
void LbFluid<T>::interpolate_velocity(std::span<const Vec3> x, std::span<Vec3> u) const {
  require_same_size(x.size(), u.size(), "interpolate_velocity");
  // A node costs ~100 times less in the whole-lattice pass than on its own.
  const bool many_points = 100 * std::int64_t(x.size()) >= box_.nodes();
  const double* field[3] = {nullptr, nullptr, nullptr};
  if (many_points) {
    for (const Vec3& at : x) require_finite(at);  // nothing may throw in the threads
    for (int a = 0; a < 3; ++a) field[a] = streamed_velocity_field(a);
  }
  const auto& n = box_.n();
#pragma omp parallel for schedule(static) if (many_points && threaded())
  for (std::size_t p = 0; p < x.size(); ++p) {
    const Stencil s = trilinear_stencil(box_, x[p]);
    Vec3 sum = Vec3::Zero();
    for (int corner = 0; corner < 8; ++corner) {
      const std::int64_t node = s.node[corner];
      Vec3 at;
      if (many_points) {
        at = {field[0][node], field[1][node], field[2][node]};
      } else {
        const int row = static_cast<int>(node / n[0]);
        at = streamed_velocity(static_cast<int>(node % n[0]), row % n[1], row / n[1]);
      }
      sum += s.weight[corner] * at;
    }
    u[p] = sum;
  }
}

template <class T>
void LbFluid<T>::spread_force(std::span<const Vec3> x, std::span<const Vec3> F) {
  require_same_size(x.size(), F.size(), "spread_force");
  for (std::size_t p = 0; p < x.size(); ++p) {
    const Stencil s = trilinear_stencil(box_, x[p]);
    for (int corner = 0; corner < 8; ++corner) {
      for (int a = 0; a < 3; ++a)
        arrays_[force_array + a][s.node[corner]] += T(s.weight[corner] * F[p][a]);
      row_forced_[s.node[corner] / box_.n()[0]] = 1;
    }
  }
}

template class LbFluid<double>;
template class LbFluid<float>;

}  // namespace cytosol
