#pragma once
// The RBC column of Table 3: DPs seeded and relaxed inside a cell (cell_seeding.hpp), then
// the minimal pair distance, the pairs closer than 2 r_h, and the leaks.
#include <cstdint>

#include "solver/confinement/cell_seeding.hpp"
#include "solver/particles/measures.hpp"

namespace cytosol::confinement {

struct CellOverlap {
  CellSeeding cell;
  particles::Overlap overlap;
};

CellOverlap overlap_replication(const Mesh& mesh, double phi, const CellSeedParams& params,
                                std::uint64_t seed);

}  // namespace cytosol::confinement
