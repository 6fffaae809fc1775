#pragma once
// A cell's cytosol as a scene part (Sections 4 and 6): DPs seeded in the cell as the
// paper does (solver/confinement/cell_seeding.hpp), their pair forces, the inner
// DP-membrane repulsion of Table A4 and their friction with the fluid. The seeding is
// read from `seeding_file` when it names an existing file for the same r_h and phi, and
// written there otherwise, so later runs start from the same relaxed state.
#include <cstddef>
#include <vector>

#include "harness/protocol.hpp"
#include "harness/protocols/cell_setup.hpp"
#include "solver/confinement/confinement_effect.hpp"
#include "solver/mesh/mesh.hpp"
#include "solver/particles/measures.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {

// dp_parameters (phi 0: no DPs) and seeding_file.
std::vector<KeySpec> cytosol_parameters();

struct Cytosol {
  std::size_t set;
  double gamma;             // DP-fluid friction, fg/us
  bool implicit;            // exchanged implicitly (dp_coupling_exchange)
  particles::Overlap seed;  // the relaxed seeding's closest pair and pairs closer than 2 r_h
  const confinement::ConfinementEffect* confinement;
};

// Fills `cell` (one cell of `mesh`, centred at centre_um as add_cell placed it) with DPs
// and adds the particle and confinement effects; the caller couples the set to the fluid.
Cytosol add_cytosol(Scene& scene, const Params& p, const Mesh& mesh, const Cell& cell,
                    const Vec3& centre_um);

}  // namespace cytosol::harness
