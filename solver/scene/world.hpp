#pragma once
// The state every effect may read or change: the box, the time, the point sets.
// The fluid lattice is owned by the fluid effect, not by the world.
#include <cstdint>
#include <vector>

#include "solver/core/domain.hpp"
#include "solver/core/points.hpp"

namespace cytosol {

struct World {
  Domain domain;
  double dt_us = 0.05;
  std::int64_t step = 0;
  std::vector<PointSet> points;  // indices are stable once the scene is built

  double time_us() const { return static_cast<double>(step) * dt_us; }
};

}  // namespace cytosol
