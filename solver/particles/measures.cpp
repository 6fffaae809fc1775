#include "solver/particles/measures.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "solver/particles/neighbour_list.hpp"

namespace cytosol::particles {

Overlap measure_overlap(const Domain& domain, std::span<const Vec3> x, double r_h_um) {
  const double contact = 2.0 * r_h_um;
  const MinImage image(domain);
  Overlap out{std::numeric_limits<double>::infinity(), 0};
  if (x.size() < 2) return out;
  // d_min may lie beyond contact: widen the search until a pair turns up; a radius of the
  // box diagonal finds every pair.
  const double widest = domain.length_um.norm();
  for (double radius = 1.5 * contact;; radius *= 2.0) {
    NeighbourList list(std::min(radius, widest), 0.0);
    list.update(domain, x);
    double d2_min = std::numeric_limits<double>::infinity();
    std::size_t n_pairs = 0;
    list.for_each_candidate([&](std::uint32_t i, std::uint32_t j) {
      const double d2 = image(x[i], x[j]).squaredNorm();
      d2_min = std::min(d2_min, d2);
      if (d2 < contact * contact) ++n_pairs;
    });
    if (d2_min < std::numeric_limits<double>::infinity() || radius >= widest)
      return {std::sqrt(d2_min), n_pairs};
  }
}

std::size_t max_partners(const Domain& domain, std::span<const Vec3> x, double cutoff_um) {
  NeighbourList list(cutoff_um, 0.0);
  list.update(domain, x);
  std::vector<std::size_t> count(x.size(), 0);
  list.for_each_candidate([&](std::uint32_t i, std::uint32_t j) {
    ++count[i];
    ++count[j];
  });
  return count.empty() ? 0 : *std::max_element(count.begin(), count.end());
}

}  // namespace cytosol::particles
