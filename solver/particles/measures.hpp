#pragma once
// Measures of a DP configuration (Table 3), linear in N, minimum image on periodic axes.
#include <cstddef>
#include <span>

#include "solver/core/domain.hpp"

namespace cytosol::particles {

struct Overlap {
  double d_min_um;      // smallest pair distance; infinity for fewer than two DPs
  std::size_t n_pairs;  // pairs closer than 2 r_h (strictly)
};

Overlap measure_overlap(const Domain& domain, std::span<const Vec3> x, double r_h_um);

// The largest number of partners closer than cutoff_um that any point has.
std::size_t max_partners(const Domain& domain, std::span<const Vec3> x, double cutoff_um);

}  // namespace cytosol::particles
