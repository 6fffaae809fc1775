#include "solver/particles/walls.hpp"

#include <algorithm>
#include <cmath>

#include "solver/particles/parallel.hpp"

namespace cytosol::particles {

SoftSphereParams mirror_wall(const SoftSphereParams& pair) {
  return {
      .a = pair.a * std::pow(2.0, -(pair.n + 1.0)), .n = pair.n, .cutoff_um = 0.5 * pair.cutoff_um};
}

std::size_t WallRepulsion::add(const Domain& domain, std::span<const Vec3> x,
                               std::span<Vec3> f) const {
  const double floor_um = 1e-6 * force_.cutoff_um();
  const auto n = static_cast<std::ptrdiff_t>(x.size());
  std::size_t outside = 0;
  for (int k = 0; k < 3; ++k) {
    if (domain.periodic[k]) continue;
    const double length = domain.length_um[k];
#pragma omp parallel for schedule(static) reduction(+ : outside) if (n >= kParallelFrom)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const double lo = x[i][k];
      const double hi = length - x[i][k];
      if (!(lo > 0.0 && hi > 0.0)) ++outside;
      f[i][k] += force_.force_nN(std::max(lo, floor_um)) - force_.force_nN(std::max(hi, floor_um));
    }
  }
  return outside;
}

}  // namespace cytosol::particles
