#pragma once
// The trilinear stencil shared by velocity interpolation and force spreading:
// the 8 nodes around a point and their weights, identical for both so the
// coupling exchanges momentum exactly.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <span>

#include "solver/core/vec.hpp"
#include "solver/fluid/box.hpp"
#include "solver/fluid/point_stencils.hpp"

namespace cytosol {

struct Stencil {
  std::int64_t node[8];
  double weight[8];  // sum to 1
};

namespace stencil_detail {

inline AxisStencil axis_stencil(double x, int n, bool periodic) {
  double s = x - 0.5;  // in units where node centres are integers
  // Inside the box floor(s / n) is 0 exactly (s / n < 1 rounds below 1): no division.
  if (periodic && !(s >= 0.0 && s < n)) s -= n * std::floor(s / n);
  s = std::clamp(s, -1.0, static_cast<double>(n));  // walled: beyond the wall is the wall
  const double floor_s = std::floor(s);
  int lo = static_cast<int>(floor_s);
  int hi = lo + 1;
  if (periodic) {  // s in [0, n] up to the fold's round-off: one wrap at most, no division
    lo += lo < 0 ? n : lo >= n ? -n : 0;
    hi += hi >= n ? -n : 0;
  } else {
    lo = std::clamp(lo, 0, n - 1);
    hi = std::clamp(hi, 0, n - 1);
  }
  return {lo, hi, s - floor_s};
}

}  // namespace stencil_detail

// x in lattice coordinates (node centres at integer + 1/2). Periodic axes wrap.
// Walled axes clamp each stencil index to the fluid nodes 0..n-1, keeping the
// weights: between a wall and the first node centre, or beyond the wall, the whole
// weight falls on the first layer (constant extrapolation). That keeps spreading
// conservative (nothing is lost into the wall) and symmetric with interpolation.
// x must be finite (see require_finite). Inline, and written in place: located points
// call it twice each, and a stencil built aside and copied stalls on the copy.
inline void point_stencil(const Box& box, const Vec3& x, PointStencil& out) {
  for (int d = 0; d < 3; ++d)
    out.axis[d] = stencil_detail::axis_stencil(x[d], box.n()[d], box.periodic(d));
}

// The same as 8 node indices; throws std::invalid_argument when x is not finite.
Stencil trilinear_stencil(const Box& box, const Vec3& x);

// The stencils of every point, grouped by slab (point_stencils.hpp). Throws
// std::invalid_argument naming the first non-finite point, before any interpolation
// or spread.
void locate_points(const Box& box, std::span<const Vec3> x, PointStencils& out);

// The same for points 0 .. count-1 at lattice positions x(p), computed where they are
// needed (twice per point: counted, then placed) rather than stored; throws as above.
template <class Position>
void locate_points(const Box& box, std::size_t count, Position&& x, PointStencils& out);

// Throws std::invalid_argument naming the point when x is not finite.
void require_finite(const Vec3& x);

template <class Position>
void locate_points(const Box& box, std::size_t count, Position&& x, PointStencils& out) {
  // Nothing may throw in the threads: a non-finite point is remembered, located at the
  // origin, and thrown for after.
  std::atomic<std::size_t> first_bad{count};
  const auto stencil_at = [&](std::size_t p, PointStencil& out) {
    const Vec3 at = x(p);
    if (at.allFinite()) return point_stencil(box, at, out);
    std::size_t seen = first_bad;
    while (p < seen && !first_bad.compare_exchange_weak(seen, p)) continue;
    point_stencil(box, Vec3::Zero(), out);
  };
  constexpr std::size_t threaded_points = 4096;  // fewer are located faster than threads fork
  out.group_by_slab(count, box.n()[1], box.n()[2], box.periodic(2), count >= threaded_points,
                    stencil_at);
  if (first_bad < count) require_finite(x(first_bad));
}

}  // namespace cytosol
