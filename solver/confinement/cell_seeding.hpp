#pragma once
// DPs seeded inside a closed mesh as the paper does (Section 4): N = round(phi V_cell /
// (4/3 pi r_h^3)) random positions in a box (the paper's "rhomboid") inscribed in the cell,
// then relaxed by particles::relax with the DP-DP soft sphere and the inner F*_soft from the
// membrane's nodes, the membrane held fixed. V_cell is the mesh's enclosed volume.
//
// The seeding's frame is the mesh translated so that the lower corner of its bounding box is
// the origin; Seeding::box is that bounding box, bounded on every axis, so the relaxed DPs
// lie in [0, L] and harness/io/seeding_io.hpp saves and reads them as they are. place_in_cell
// puts them into a cell placed by make_cell_points.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/confinement/confinement_params.hpp"
#include "solver/mesh/mesh.hpp"
#include "solver/particles/seeding.hpp"

namespace cytosol::confinement {

// The box the seeds are drawn in: the inscribed box, or the mesh's bounding box (seeds
// outside the mesh are drawn again in both; beyond the paper, to see what its choice does).
enum class SeedRegion { inscribed_box, whole_cell };

struct CellSeedParams {
  // The DP-DP relaxation; its r_h_um is the DPs' radius. Its wall and extra_forces are
  // replaced: the membrane confines.
  particles::RelaxParams relax;
  ConfinementParams membrane;
  SeedRegion region = SeedRegion::inscribed_box;
};

// Table A3 DP-DP soft sphere (particles::paper_relaxation), Table A4 inner F*_soft, the
// inscribed box.
CellSeedParams paper_cell_seeding(double r_h_um);

// A maximal box inside the mesh, centred at the centre of its bounding box: grown in the
// bounding box's shape until it touches the membrane, then axis by axis, in steps of 10, 1 and
// 0.1 %, while no node lies inside it and its edges (sampled at half the mean mesh edge) lie
// inside the mesh. Throws std::invalid_argument when that centre is outside the mesh.
Eigen::AlignedBox3d inscribed_box(const Mesh& mesh);

struct CellSeeding {
  particles::Seeding seeding;
  particles::RelaxResult relax;
  Eigen::AlignedBox3d seed_box;  // where the seeds were drawn, seeding frame
  std::size_t leaks = 0;         // relaxed DPs outside the mesh
};

// Same seed, same bits. Throws std::invalid_argument for a mesh c* does not close
// (edge_rule.hpp) or a bad phi or r_h.
CellSeeding seed_in_cell(const Mesh& mesh, double phi, const CellSeedParams& params,
                         std::uint64_t seed);

// The seeding's DPs for a cell of `mesh` placed with its node centroid at centre_um, as
// make_cell_points places it.
std::vector<Vec3> place_in_cell(const particles::Seeding& seeding, const Mesh& mesh,
                                const Vec3& centre_um);

}  // namespace cytosol::confinement
