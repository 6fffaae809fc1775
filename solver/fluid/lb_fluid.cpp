#include "solver/fluid/lb_fluid.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "solver/fluid/equilibrium.hpp"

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
      row_forced_{std::vector<std::uint8_t>(box_.rows(), 0),
                  std::vector<std::uint8_t>(box_.rows(), 0)},
      zero_row_(p.n[0], T(0)) {
  // First touch: the rows' pages land on the threads that sweep them (same schedule).
  // Ghost sites too (a sweep fills them before use), so a checkpoint never holds
  // uninitialised memory.
#pragma omp parallel for schedule(static) if (threaded())
  for (int row = 0; row < box_.rows(); ++row) {
    for (int a = 0; a < arrays; ++a)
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
}

template <class T>
void LbFluid<T>::initialise(double rho, const Vec3& u) {
#pragma omp parallel for schedule(static) if (threaded())
  for (int row = 0; row < box_.rows(); ++row)
    for (std::int64_t n = box_.row_start(row); n < box_.row_start(row + 1); ++n)
      set_equilibrium(n, rho, u);
  fields_initial_ = true;
  streamed_field_valid_ = false;
}

template <class T>
void LbFluid<T>::initialise_node(int i, int j, int k, double rho, const Vec3& u) {
  set_equilibrium(checked_node(i, j, k), rho, u);
  fields_initial_ = true;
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
  for (int a = 0; a < 3; ++a) force(force_set_, a)[node] += T(f[a]);
  row_forced_[force_set_][node / box_.n()[0]] = 1;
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
void LbFluid<T>::interpolate_velocity(const PointStencils& at, std::span<Vec3> u) const {
  require_same_size(at.size(), u.size(), "interpolate_velocity");
  // A node costs ~100 times less in the whole-lattice pass than on its own.
  const bool many_points = 100 * std::int64_t(at.size()) >= box_.nodes();
  const double* field[3] = {nullptr, nullptr, nullptr};
  if (many_points)
    for (int a = 0; a < 3; ++a) field[a] = streamed_velocity_field(a);
      // In slab order, which walks the lattice in memory order.
#pragma omp parallel for schedule(static) if (many_points && threaded())
  for (std::size_t k = 0; k < at.size(); ++k) {
    Vec3 sum = Vec3::Zero();
    at.stencil(k).for_each_corner([&](int x, int y, int z, double weight) {
      if (many_points) {
        const std::int64_t node = box_.node(x, y, z);
        sum += weight * Vec3(field[0][node], field[1][node], field[2][node]);
      } else {
        sum += weight * streamed_velocity(x, y, z);
      }
    });
    u[at.point(k)] = sum;
  }
}

template <class T>
void LbFluid<T>::spread_force(const PointStencils& at, std::span<const Vec3> F) {
  require_same_size(at.size(), F.size(), "spread_force");
  constexpr std::size_t prefetch_ahead = 16;
  // Few points (a sphere's 304 nodes) spread faster than threads fork.
  const bool threads = threaded() && at.size() >= 4096;
  const int ny = box_.n()[1];
  at.for_each_by_slab(threads, [&](std::size_t k, std::size_t end) {
    // F is in the caller's, often random, order: each point's 24 RMWs leave
    // too few in flight to hide a miss on it, so fetch it ahead (measured
    // 3x on a random suspension: bench_fluid BM_FluidPoints).
    if (k + prefetch_ahead < end) __builtin_prefetch(&F[at.point(k + prefetch_ahead)]);
    const Vec3& f = F[at.point(k)];
    at.stencil(k).for_each_corner([&](int x, int y, int z, double weight) {
      const std::int64_t node = box_.node(x, y, z);
      for (int a = 0; a < 3; ++a) force(force_set_, a)[node] += T(weight * f[a]);
      row_forced_[force_set_][y + ny * z] = 1;
    });
  });
}

template class LbFluid<double>;
template class LbFluid<float>;

}  // namespace cytosol
