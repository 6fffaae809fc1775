#include "solver/particles/brute_force.hpp"

#include <algorithm>
#include <limits>

namespace cytosol::particles {
namespace {

template <class F>
void for_each_pair(const Domain& domain, std::span<const Vec3> x, F&& f) {
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j) f(i, j, domain.separation(x[i], x[j]).norm());
}

}  // namespace

std::vector<PointPair> brute_force_pairs(const Domain& domain, std::span<const Vec3> x,
                                         double cutoff_um) {
  std::vector<PointPair> pairs;
  for_each_pair(domain, x, [&](std::uint32_t i, std::uint32_t j, double d) {
    if (d < cutoff_um) pairs.emplace_back(i, j);
  });
  return pairs;
}

Overlap brute_force_overlap(const Domain& domain, std::span<const Vec3> x, double r_h_um) {
  Overlap out{std::numeric_limits<double>::infinity(), 0};
  for_each_pair(domain, x, [&](std::uint32_t, std::uint32_t, double d) {
    out.d_min_um = std::min(out.d_min_um, d);
    if (d < 2.0 * r_h_um) ++out.n_pairs;
  });
  return out;
}

}  // namespace cytosol::particles
