#pragma once
// atan2(y, x) as bending needs it once per hinge and step: the membrane's hinges lie within
// 45 degrees of flat (|y| <= x), where a table and a short series are exact to round-off and
// cost a third of the library's call (perf: libm's atan2 was 40% of bending, the spills around
// the call another 13%). Elsewhere it is std::atan2.
#include <array>
#include <cmath>

namespace cytosol {

// atan(k / 8), k = 0..8, from std::atan.
extern const std::array<double, 9> kAtanEighths;

inline double atan2_octant(double y, double x) {
  const double t = std::abs(y) / x;
  if (!(x > 0.0 && t <= 1.0)) return std::atan2(y, x);
  // atan t = atan c + atan u with c = k / 8 the nearest eighth and u = (t - c) / (1 + t c),
  // so |u| <= 1/16.
  const int k = static_cast<int>(8.0 * t + 0.5);
  const double c = 0.125 * k;
  const double u = (t - c) / (1.0 + t * c);
  // atan u = u (1 - u^2/3 + u^4/5 - ... + u^12/13), leaving below u^15 / 15 < 1e-18 u.
  const double z = u * u;
  const double series =
      u * (1.0 +
           z * (-1.0 / 3 +
                z * (1.0 / 5 + z * (-1.0 / 7 + z * (1.0 / 9 + z * (-1.0 / 11 + z * (1.0 / 13)))))));
  return std::copysign(kAtanEighths[k] + series, y);
}

}  // namespace cytosol
