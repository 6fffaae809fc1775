#include "solver/mesh/make_sphere.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/mesh/icosphere.hpp"

namespace cytosol {

Mesh make_sphere(double radius_um, int nodes) {
  if (!(radius_um > 0.0) || !std::isfinite(radius_um))
    throw std::invalid_argument("sphere radius_um must be > 0, got " + std::to_string(radius_um));
  Mesh m = make_unit_sphere(nodes);
  for (Vec3& x : m.nodes) x *= radius_um;
  return m;
}

}  // namespace cytosol
