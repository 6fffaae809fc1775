#pragma once
// Characteristic time of a decaying ratio r(t), r(0) = 1 (Eq. 7, Figure 6).
// The decay is not a single exponential, so t_c depends on how it is read;
// all three readings are returned.
#include <vector>

namespace cytosol::harness {

struct RelaxationTimes {
  double t_c = 0;        // least squares of r = exp(-t / t_c) over the window
  double t_c_free = 0;   // ln r = ln A - t / t_c with a free amplitude A
  double amplitude = 0;  // that A
  double t_1e = 0;       // first time r falls below 1/e (linear interpolation); 0 if never
};

// t and r sampled together; only samples with t <= window and r > 0 enter the fits.
RelaxationTimes fit_relaxation(const std::vector<double>& t, const std::vector<double>& r,
                               double window);

}  // namespace cytosol::harness
