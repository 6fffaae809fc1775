#include "harness/measure/boundary_correction.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cytosol::harness {

double stokes_velocity_um_us(double force_nN, double eta_mPas, double radius_um) {
  return force_nN / (6.0 * std::numbers::pi * eta_mPas * radius_um);
}

double stokes_viscosity_mPas(double force_nN, double radius_um, double v_um_us) {
  return force_nN / (6.0 * std::numbers::pi * radius_um * v_um_us);
}

namespace {

// The number of distinct R/L among valid pairs; throws naming the fit and the first bad pair.
std::size_t distinct_pairs(const char* fit, const std::vector<double>& x,
                           const std::vector<double>& ratio) {
  if (x.empty() || x.size() != ratio.size())
    throw std::invalid_argument(std::string(fit) + ": needs one or more (R/L, v/v_inf) pairs");
  std::set<double> distinct;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0 && x[i] < 0.5) || !std::isfinite(ratio[i])) {
      std::ostringstream m;
      m << fit << ": pair " << i << " (R/L " << x[i] << ", v/v_inf " << ratio[i]
        << ") needs R/L in (0, 0.5) and a finite ratio";
      throw std::invalid_argument(m.str());
    }
    distinct.insert(x[i]);
  }
  return distinct.size();
}

}  // namespace

FirstReflection fit_first_reflection(const std::vector<double>& x,
                                     const std::vector<double>& ratio) {
  if (distinct_pairs("fit_first_reflection", x, ratio) < 2)
    throw std::invalid_argument("fit_first_reflection: needs two or more distinct R/L");
  // Least squares of the straight line v / v_inf = s - (s a) x.
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sx += x[i], sy += ratio[i], sxx += x[i] * x[i], sxy += x[i] * ratio[i];
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  FirstReflection f;
  f.s = (sy - slope * sx) / n;
  f.a = -slope / f.s;
  f.points = static_cast<int>(x.size());
  return f;
}

BoundaryCorrection fit_boundary_correction(const std::vector<double>& x,
                                           const std::vector<double>& ratio) {
  const std::size_t distinct = distinct_pairs("fit_boundary_correction", x, ratio);
  BoundaryCorrection c;
  c.points = static_cast<int>(x.size());
  // Normal equations of y = 1 - v / v_inf = a x - b x^3 (2 x 2, or a alone).
  double xx = 0, x4 = 0, x6 = 0, xy = 0, x3y = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xi = x[i], x3 = xi * xi * xi, y = 1.0 - ratio[i];
    xx += xi * xi, x4 += xi * x3, x6 += x3 * x3, xy += xi * y, x3y += x3 * y;
  }
  if (distinct == 1) {
    c.a = xy / xx;
  } else {
    const double det = xx * x6 - x4 * x4;  // > 0 for two or more distinct x > 0 (Cauchy-Schwarz)
    c.a = (xy * x6 - x4 * x3y) / det;
    c.b = (xy * x4 - xx * x3y) / det;
  }
  return c;
}

double velocity_ratio(const BoundaryCorrection& c, double x) {
  return 1.0 - c.a * x + c.b * x * x * x;
}

double corrected_velocity(const BoundaryCorrection& c, double v, double x) {
  const double r = velocity_ratio(c, x);
  if (!(r > 0.0)) {
    std::ostringstream m;
    m << "corrected_velocity: the boundary correction (a " << c.a << ", b " << c.b
      << ") gives v/v_inf = " << r << " at R/L = " << x << "; it was not fitted that far";
    throw std::invalid_argument(m.str());
  }
  return v / r;
}

}  // namespace cytosol::harness
