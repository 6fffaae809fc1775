#include "harness/measure/relaxation_fit.hpp"

#include <cmath>
#include <stdexcept>

#include "harness/measure/line_fit.hpp"

namespace cytosol::harness {
namespace {
// Minimises sum (r_i - exp(-t_i k))^2 over k by Newton steps from the log-slope guess.
double fit_rate(const std::vector<double>& t, const std::vector<double>& r, double k) {
  for (int it = 0; it < 50; ++it) {
    double g = 0, h = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double e = std::exp(-k * t[i]), res = e - r[i];
      g += res * (-t[i] * e);
      h += t[i] * t[i] * e * (2 * e - r[i]);
    }
    if (h <= 0) break;
    const double step = g / h;
    k = std::max(0.5 * k, k - step);
    if (std::abs(step) < 1e-12 * k) break;
  }
  return k;
}
}  // namespace

RelaxationTimes fit_relaxation(const std::vector<double>& t, const std::vector<double>& r,
                               double window) {
  std::vector<double> tw, rw, lnr;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] <= window && r[i] > 0)
      tw.push_back(t[i]), rw.push_back(r[i]), lnr.push_back(std::log(r[i]));
  if (tw.size() < 3)
    throw std::invalid_argument("fit_relaxation: fewer than three samples in the window");
  RelaxationTimes out;
  const LineFit free = fit_line(tw, lnr);
  out.t_c_free = -1.0 / free.slope;
  out.amplitude = std::exp(free.intercept);
  out.t_c = 1.0 / fit_rate(tw, rw, std::max(-free.slope, 1e-30));
  for (std::size_t i = 1; i < t.size(); ++i)
    if (r[i] < std::exp(-1.0) && r[i - 1] >= std::exp(-1.0)) {
      out.t_1e = t[i - 1] + (t[i] - t[i - 1]) * (r[i - 1] - std::exp(-1.0)) / (r[i - 1] - r[i]);
      break;
    }
  return out;
}

}  // namespace cytosol::harness
