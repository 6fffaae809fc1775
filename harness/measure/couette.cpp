#include "harness/measure/couette.hpp"

namespace cytosol::harness {

std::vector<double> layer_mean_ux(const Fluid& fluid) {
  const int nz = fluid.params().n[2];
  std::vector<double> u(nz, 0.0);
  for (int k = 0; k < nz; ++k) u[k] = fluid.mean_velocity(2, k).x();
  return u;
}

}  // namespace cytosol::harness
