#pragma once
// A cell's cytosol as a scene part (Sections 4 and 6): DPs seeded in the cell as the
// paper does (solver/confinement/cell_seeding.hpp), their pair forces, the inner
// DP-membrane repulsion of Table A4 and their friction with the fluid. The seeding is
// read from `seeding_file` when it names an existing file made as this case makes it, and
// written there otherwise, so later runs start from the same relaxed state.
#include <cstddef>
#include <vector>

#include "harness/protocol.hpp"
#include "harness/protocols/cell_setup.hpp"
#include "solver/confinement/cell_seeding.hpp"
#include "solver/confinement/confinement_effect.hpp"
#include "solver/mesh/mesh.hpp"
#include "solver/particles/measures.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {

// dp_parameters (phi 0: no DPs), c_star_r_h and seeding_file.
std::vector<KeySpec> cytosol_parameters();

// c_star_r_h: the inner F*_soft's cutoff c* in units of r_h. The paper tunes c* to the mesh
// (Section 4); Table A4 gives 2 r_h for its mesh.
KeySpec c_star_parameter();

// Table A4's inner DP-membrane repulsion with the case's r_h_um and c_star_r_h.
confinement::ConfinementParams inner_confinement(const Params& p);

// The paper's seeding in a cell (cell_seeding.hpp) with that inner repulsion.
confinement::CellSeedParams cell_seeding_params(const Params& p);

// The relaxed seeding in `mesh` (placed as seed_in_cell places it) and its overlap:
// read from seeding_file when the file holds the case's r_h_um, phi, seed and c*; seeded and
// written there when the file does not exist. Throws BadInput naming the file when it holds
// another seeding.
particles::Seeding cell_seeding(const Params& p, const Mesh& mesh, particles::Overlap& overlap);

struct Cytosol {
  std::size_t set;
  double gamma;             // DP-fluid friction, pg/us
  bool implicit;            // exchanged implicitly (dp_coupling_exchange)
  particles::Overlap seed;  // the relaxed seeding's closest pair and pairs closer than 2 r_h
  const confinement::ConfinementEffect* confinement;
};

// Fills `cell` (one cell of `mesh`, centred at centre_um as add_cell placed it) with DPs
// and adds the particle and confinement effects; the caller couples the set to the fluid.
Cytosol add_cytosol(Scene& scene, const Params& p, const Mesh& mesh, const Cell& cell,
                    const Vec3& centre_um);

}  // namespace cytosol::harness
