#pragma once
// The DP-DP forces of a suspension: one conservative force plus DPD, summed over a list.
#include <span>

#include "solver/particles/conservative.hpp"
#include "solver/particles/dpd.hpp"
#include "solver/particles/pair_sum.hpp"

namespace cytosol::particles {

struct PairForces {
  Conservative conservative = NoConservative{};
  DpdDissipative dpd{DpdParams{.gamma_par = 0.0, .gamma_perp = 0.0}};  // inactive: skipped

  // Largest cutoff of the active forces; 0 when there is none.
  double cutoff_um() const;
};

// Adds the pair forces to f (point order). v_slot holds the velocities in the list's slot
// order and is read only when DPD is active. Stats count pairs within cutoff_um().
PairStats add_pair_forces(const PairForces& forces, const NeighbourList& list, const Domain& domain,
                          std::span<const Vec3> v_slot, double close_um, PairSum& sum,
                          std::span<Vec3> f);

}  // namespace cytosol::particles
