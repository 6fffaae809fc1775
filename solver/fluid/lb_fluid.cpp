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
  forget_streamed_field();
}

template <class T>
void LbFluid<T>::initialise_node(int i, int j, int k, double rho, const Vec3& u) {
  set_equilibrium(checked_node(i, j, k), rho, u);
  fields_initial_ = true;
  forget_streamed_field();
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
Vec3 LbFluid<T>::interpolate(const PointStencil& s, const StreamedField& from) const {
  if (!from.complete) require_streamed_rows(s);
  Vec3 sum = Vec3::Zero();
  s.for_each_corner([&](int x, int y, int z, double weight) {
    const std::int64_t node = box_.node(x, y, z);
    sum += weight * Vec3(from.axis[0][node], from.axis[1][node], from.axis[2][node]);
  });
  return sum;
}

template <class T>
void LbFluid<T>::spread(const PointStencil& s, const Vec3& f) {
  // Sizes and arrays in locals: the byte stores may alias the members, which the
  // compiler would otherwise reload for each corner (box_.node's numbering).
  const std::int64_t nx = box_.n()[0], ny = box_.n()[1];
  T* const into[3] = {force(force_set_, 0), force(force_set_, 1), force(force_set_, 2)};
  std::uint8_t* const forced = row_forced_[force_set_].data();
  s.for_each_corner([&](int x, int y, int z, double weight) {
    const std::int64_t row = y + ny * z, node = x + nx * row;
    for (int a = 0; a < 3; ++a) into[a][node] += T(weight * f[a]);
    forced[row] = 1;
  });
}

template <class T>
void LbFluid<T>::interpolate_velocity(const PointStencils& at, std::span<Vec3> u) const {
  require_same_size(at.size(), u.size(), "interpolate_velocity");
  const StreamedField from = streamed_field(at.size());
  // By slab, so that points computing a row never share one; in slab order, which
  // walks the lattice in memory order.
  at.for_each_by_slab(threaded_spread(at.size()), [&](std::size_t k, std::size_t) {
    u[at.point(k)] = interpolate(at.stencil(k), from);
  });
}

template <class T>
void LbFluid<T>::spread_force(const PointStencils& at, std::span<const Vec3> F) {
  require_same_size(at.size(), F.size(), "spread_force");
  constexpr std::size_t prefetch_ahead = 16;
  at.for_each_by_slab(threaded_spread(at.size()), [&](std::size_t k, std::size_t end) {
    // F is in the caller's, often random, order: each point's 24 RMWs leave
    // too few in flight to hide a miss on it, so fetch it ahead (measured
    // 3x on a random suspension: bench_fluid BM_FluidPoints).
    if (k + prefetch_ahead < end) __builtin_prefetch(&F[at.point(k + prefetch_ahead)]);
    spread(at.stencil(k), F[at.point(k)]);
  });
}

template <class T>
void LbFluid<T>::exchange(const PointStencils& at, PointExchange& rule) {
  const StreamedField from = streamed_field(at.size());
  constexpr std::size_t chunk = 256;  // a chunk's u and F: 12 kB, in L1
  at.for_each_slab(threaded_spread(at.size()), [&](std::size_t begin, std::size_t end) {
    Vec3 u[chunk], F[chunk];
    for (std::size_t first = begin; first < end; first += chunk) {
      const std::size_t n = std::min(chunk, end - first);
      for (std::size_t j = 0; j < n; ++j) u[j] = interpolate(at.stencil(first + j), from);
      rule.forces(at, first, std::span<const Vec3>(u, n), std::span<Vec3>(F, n));
      for (std::size_t j = 0; j < n; ++j) spread(at.stencil(first + j), F[j]);
    }
  });
}

template class LbFluid<double>;
template class LbFluid<float>;

}  // namespace cytosol
