#pragma once
// O(N^2) references for tests: every pair, minimum image by Domain::separation.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "solver/core/domain.hpp"
#include "solver/particles/measures.hpp"

namespace cytosol::particles {

using PointPair = std::pair<std::uint32_t, std::uint32_t>;

// Pairs (i < j) closer than cutoff_um, sorted.
std::vector<PointPair> brute_force_pairs(const Domain& domain, std::span<const Vec3> x,
                                         double cutoff_um);

Overlap brute_force_overlap(const Domain& domain, std::span<const Vec3> x, double r_h_um);

}  // namespace cytosol::particles
