#include "solver/fluid/stencil.hpp"

#include <sstream>
#include <stdexcept>

namespace cytosol {

void require_finite(const Vec3& x) {
  if (x.allFinite()) return;
  std::ostringstream msg;
  msg << "fluid: interpolation point (" << x.transpose() << ") is not finite";
  throw std::invalid_argument(msg.str());
}

Stencil trilinear_stencil(const Box& box, const Vec3& x) {
  require_finite(x);
  PointStencil at;
  point_stencil(box, x, at);
  Stencil s;
  int corner = 0;
  at.for_each_corner([&](int i, int j, int k, double weight) {
    s.node[corner] = box.node(i, j, k);
    s.weight[corner++] = weight;
  });
  return s;
}

void locate_points(const Box& box, std::span<const Vec3> x, PointStencils& out) {
  locate_points(
      box, x.size(), [x](std::size_t p) { return x[p]; }, out);
}

}  // namespace cytosol
