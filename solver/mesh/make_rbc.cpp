#include "solver/mesh/make_rbc.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/mesh/icosphere.hpp"

namespace cytosol {

double EvansFung::r_um(double t) const { return R0_um * std::sin(t); }

double EvansFung::half_thickness_um(double t) const {
  const double rho2 = std::sin(t) * std::sin(t);
  return 0.5 * R0_um * std::cos(t) * (c0 + c2 * rho2 + c4 * rho2 * rho2);
}

namespace {

// Arclength s(t) of the meridian from the pole, tabulated as a polyline; the
// map only needs it to a few digits (every mapped node lies on the shape for
// any t).
class MeridianArclength {
 public:
  explicit MeridianArclength(const EvansFung& shape) {
    constexpr int n = 4096;
    for (int k = 0; k <= n; ++k) t_.push_back(0.5 * std::numbers::pi * k / n);
    s_.push_back(0.0);
    for (int k = 1; k <= n; ++k)
      s_.push_back(s_.back() +
                   std::hypot(shape.r_um(t_[k]) - shape.r_um(t_[k - 1]),
                              shape.half_thickness_um(t_[k]) - shape.half_thickness_um(t_[k - 1])));
  }
  // The t at which s(t) is `fraction` of the pole-to-rim arclength.
  double t_at(double fraction) const {
    const double s = std::clamp(fraction, 0.0, 1.0) * s_.back();
    const auto k = std::clamp<std::ptrdiff_t>(
        std::upper_bound(s_.begin(), s_.end(), s) - s_.begin(), 1, std::ssize(s_) - 1);
    const double w = (s - s_[k - 1]) / (s_[k] - s_[k - 1]);
    return t_[k - 1] + w * (t_[k] - t_[k - 1]);
  }

 private:
  std::vector<double> t_, s_;
};

}  // namespace

Mesh make_rbc(int nodes, double diameter_um) {
  if (!(diameter_um > 0.0) || !std::isfinite(diameter_um))
    throw std::invalid_argument("rbc diameter_um must be > 0, got " + std::to_string(diameter_um));
  EvansFung shape;
  shape.R0_um = 0.5 * diameter_um;
  const MeridianArclength meridian(shape);
  Mesh m = make_unit_sphere(nodes);
  for (Vec3& x : m.nodes) {
    const double theta = std::acos(std::min(1.0, std::abs(x.z())));
    const double t = meridian.t_at(theta / (0.5 * std::numbers::pi));
    const double phi = std::atan2(x.y(), x.x());
    const double r = shape.r_um(t);
    x = Vec3(r * std::cos(phi), r * std::sin(phi),
             std::copysign(shape.half_thickness_um(t), x.z()));
  }
  return m;
}

}  // namespace cytosol
