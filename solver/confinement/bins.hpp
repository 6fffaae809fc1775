#pragma once
// Bounding boxes and uniform bins, shared by the node grid and the inside test.
#include <algorithm>
#include <cmath>
#include <span>

#include "solver/core/vec.hpp"

namespace cytosol::confinement {

// The bounding box of the finite nodes (empty when there are none).
inline Eigen::AlignedBox3d node_box(std::span<const Vec3> nodes) {
  Eigen::AlignedBox3d box;
  for (const Vec3& x : nodes)
    if (x.allFinite()) box.extend(x);  // a non-finite node is the membrane watchdog's to report
  return box;
}

// The same, or the origin's (empty) box when no node is finite: what grids and tests bin over.
inline Eigen::AlignedBox3d nonempty_node_box(std::span<const Vec3> nodes) {
  Eigen::AlignedBox3d box = node_box(nodes);
  if (box.isEmpty()) box.extend(Vec3::Zero());
  return box;
}

// The bin of coordinate x among n bins of width 1 / inv_width from lo; coordinates beyond
// either end (and NaN) go to the end bins.
inline int bin_index(double x, double lo, double inv_width, int n) {
  const double t = std::floor((x - lo) * inv_width);
  return t >= 0.0 ? static_cast<int>(std::min(t, n - 1.0)) : 0;
}

}  // namespace cytosol::confinement
