#include "solver/fluid/stencil.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cytosol {
namespace {

AxisStencil axis_stencil(double x, int n, bool periodic) {
  double s = x - 0.5;  // in units where node centres are integers
  if (periodic) s -= n * std::floor(s / n);
  s = std::clamp(s, -1.0, static_cast<double>(n));  // walled: beyond the wall is the wall
  const double floor_s = std::floor(s);
  int lo = static_cast<int>(floor_s);
  int hi = lo + 1;
  if (periodic) {
    lo %= n;
    hi %= n;
  } else {
    lo = std::clamp(lo, 0, n - 1);
    hi = std::clamp(hi, 0, n - 1);
  }
  return {lo, hi, s - floor_s};
}

// Points at or above this count are located on the threads.
constexpr std::size_t threaded_points = 4096;

}  // namespace

void require_finite(const Vec3& x) {
  if (x.allFinite()) return;
  std::ostringstream msg;
  msg << "fluid: interpolation point (" << x.transpose() << ") is not finite";
  throw std::invalid_argument(msg.str());
}

PointStencil point_stencil(const Box& box, const Vec3& x) {
  PointStencil s;
  for (int d = 0; d < 3; ++d) s.axis[d] = axis_stencil(x[d], box.n()[d], box.periodic(d));
  return s;
}

Stencil trilinear_stencil(const Box& box, const Vec3& x) {
  require_finite(x);
  Stencil s;
  int corner = 0;
  point_stencil(box, x).for_each_corner([&](int i, int j, int k, double weight) {
    s.node[corner] = box.node(i, j, k);
    s.weight[corner++] = weight;
  });
  return s;
}

void locate_points(const Box& box, std::span<const Vec3> x, PointStencils& out) {
  for (const Vec3& at : x) require_finite(at);  // nothing may throw in the threads
  auto& stencils = out.by_point();
  stencils.resize(x.size());
#pragma omp parallel for schedule(static) if (x.size() >= threaded_points)
  for (std::size_t p = 0; p < x.size(); ++p) stencils[p] = point_stencil(box, x[p]);
  out.group_by_slab(box.n()[1], box.n()[2], box.periodic(2));
}

}  // namespace cytosol
