#pragma once
// The trilinear stencil shared by velocity interpolation and force spreading:
// the 8 nodes around a point and their weights, identical for both so the
// coupling exchanges momentum exactly.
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

// x in lattice coordinates (node centres at integer + 1/2). Periodic axes wrap.
// Walled axes clamp each stencil index to the fluid nodes 0..n-1, keeping the
// weights: between a wall and the first node centre, or beyond the wall, the whole
// weight falls on the first layer (constant extrapolation). That keeps spreading
// conservative (nothing is lost into the wall) and symmetric with interpolation.
// x must be finite (see require_finite).
PointStencil point_stencil(const Box& box, const Vec3& x);

// The same as 8 node indices; throws std::invalid_argument when x is not finite.
Stencil trilinear_stencil(const Box& box, const Vec3& x);

// The stencils of every point, grouped by slab (point_stencils.hpp). Throws
// std::invalid_argument naming the first non-finite point, before any work.
void locate_points(const Box& box, std::span<const Vec3> x, PointStencils& out);

// Throws std::invalid_argument naming the point when x is not finite.
void require_finite(const Vec3& x);

}  // namespace cytosol
