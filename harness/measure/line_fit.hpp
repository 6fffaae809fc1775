#pragma once
// Least-squares straight line y = a + b x with the standard error of the slope.
#include <vector>

namespace cytosol::harness {

struct LineFit {
  double intercept = 0, slope = 0, slope_stderr = 0;
};

// Needs at least two distinct x; the stderr needs at least three points.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace cytosol::harness
