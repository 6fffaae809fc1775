#include "solver/fluid/stencil.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cytosol {
namespace {

struct AxisStencil {
  int lo, hi;  // node indices
  double t;    // weight of hi
};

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

}  // namespace

void require_finite(const Vec3& x) {
  if (x.allFinite()) return;
  std::ostringstream msg;
  msg << "fluid: interpolation point (" << x.transpose() << ") is not finite";
  throw std::invalid_argument(msg.str());
}

Stencil trilinear_stencil(const Box& box, const Vec3& x) {
  require_finite(x);
  AxisStencil a[3];
  for (int d = 0; d < 3; ++d) a[d] = axis_stencil(x[d], box.n()[d], box.periodic(d));
  Stencil s;
  for (int corner = 0; corner < 8; ++corner) {
    const bool up[3] = {(corner & 1) != 0, (corner & 2) != 0, (corner & 4) != 0};
    double weight = 1.0;
    int at[3];
    for (int d = 0; d < 3; ++d) {
      at[d] = up[d] ? a[d].hi : a[d].lo;
      weight *= up[d] ? a[d].t : 1.0 - a[d].t;
    }
    s.node[corner] = box.node(at[0], at[1], at[2]);
    s.weight[corner] = weight;
  }
  return s;
}

}  // namespace cytosol
