#include "solver/confinement/cell_overlap.hpp"

namespace cytosol::confinement {

CellOverlap overlap_replication(const Mesh& mesh, double phi, const CellSeedParams& params,
                                std::uint64_t seed) {
  CellOverlap out{.cell = seed_in_cell(mesh, phi, params, seed), .overlap = {}};
  const particles::Seeding& s = out.cell.seeding;
  out.overlap = particles::measure_overlap(s.box, s.x, s.r_h_um);
  return out;
}

}  // namespace cytosol::confinement
