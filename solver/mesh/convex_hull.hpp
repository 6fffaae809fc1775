#pragma once
// Convex hull of a point set in 3D, by incremental insertion (O(n^2), meant for
// the few thousand nodes of a cell mesh).
#include <span>
#include <vector>

#include "solver/mesh/mesh.hpp"

namespace cytosol {

// Triangles (indices into points) of the hull, counter-clockwise seen from
// outside. Points inside the hull, or within a relative 1e-12 of it, appear in
// no triangle. Throws std::invalid_argument if all points are coplanar.
std::vector<Triangle> convex_hull(std::span<const Vec3> points);

}  // namespace cytosol
