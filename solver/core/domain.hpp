#pragma once
// The simulation box in um: [0, L) on each axis, periodic or bounded by walls.
// With a lattice the box is the lattice (L = n * agrid), walls sit on its faces.
#include <array>
#include <cmath>

#include "solver/core/vec.hpp"

namespace cytosol {

struct Domain {
  Vec3 length_um = Vec3::Constant(1.0);
  std::array<bool, 3> periodic{true, true, true};

  // Shortest separation a - b under the periodic axes (minimum image).
  Vec3 separation(const Vec3& a, const Vec3& b) const {
    Vec3 d = a - b;
    for (int k = 0; k < 3; ++k)
      if (periodic[k]) d[k] -= length_um[k] * std::round(d[k] / length_um[k]);
    return d;
  }
  // Position folded back into the box on the periodic axes.
  Vec3 fold(Vec3 x) const {
    for (int k = 0; k < 3; ++k)
      // Inside the box floor(x / L) is 0 exactly (x / L < 1 rounds below 1): no division.
      if (periodic[k] && !(x[k] >= 0.0 && x[k] < length_um[k]))
        x[k] -= length_um[k] * std::floor(x[k] / length_um[k]);
    return x;
  }
  double volume_um3() const { return length_um.prod(); }
};

}  // namespace cytosol
