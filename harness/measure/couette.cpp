#include "harness/measure/couette.hpp"

namespace cytosol::harness {

std::vector<double> layer_mean_ux(const Fluid& fluid) {
  const auto& n = fluid.params().n;
  std::vector<double> u(n[2], 0.0);
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) u[k] += fluid.velocity(i, j, k).x();
    u[k] /= double(n[0]) * n[1];
  }
  return u;
}

}  // namespace cytosol::harness
