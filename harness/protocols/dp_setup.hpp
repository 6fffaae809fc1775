#pragma once
// A DP suspension as a scene part, shared by the protocols with DPs (the parallel
// plates, the drag in a suspension, the cytosol of the RBC): the parameters of
// Section 4 and Table A3, the point set, the pair forces and the DP-fluid friction.
#include <functional>
#include <string>
#include <vector>

#include "harness/protocol.hpp"
#include "solver/core/points.hpp"
#include "solver/particles/particle_effect.hpp"
#include "solver/particles/seeding.hpp"

namespace cytosol::harness {

// The protocol's own defaults for the suspension (the paper uses different ones per experiment).
struct DpDefaults {
  double phi = 0.5;
  double r_h_um = 0.5;
  double gamma_dpd = 3.0;  // nN s/m
  // ESPResSo couples every particle to the fluid with one friction: by default the DPs
  // take the 1002-node RBC's (the group's rule gives 0.485 nN s/m in 1.2 mPa s), so
  // every viscometer measures the cytosol the cells hold.
  std::string coupling_rule = "fixed";
  double coupling_pg_us = 0.5;  // nN s/m
};

// phi, r_h_um, gamma_dpd, conservative, conservative_without_dpd, dp_mass_pg,
// dp_coupling_rule, dp_coupling_pg_us, dp_coupling_exchange, seed.
std::vector<KeySpec> dp_parameters(const DpDefaults& defaults);

// A point set "dps" at the seeded positions, at rest, with the case's DP mass.
PointSet make_dp_set(const std::vector<Vec3>& x_um, const Params& p);

// The pair forces: `conservative` with DPD when gamma_dpd > 0, else
// `conservative_without_dpd` (Figure 5 uses the soft sphere for gamma_dpd = 0).
particles::ParticleParams dp_particles(const Params& p);

// seeding_file: where a relaxed seeding is kept, so that later runs (and the ESPResSo peer,
// bench/peers/espresso/) start from the same positions.
KeySpec seeding_file_parameter();

// The seeding of seeding_file when the key names an existing file, which must have been made
// with the case's r_h_um, phi and seed and this c* (BadInput naming the file otherwise); else
// seed(), written to seeding_file when the key names one.
particles::Seeding saved_or_seeded(const Params& p, double c_star_um,
                                   const std::function<particles::Seeding()>& seed);

// DP-fluid friction, pg/us: Stokes' 6 pi eta r_h, or the case's fixed value.
double dp_coupling_gamma(const Params& p);
// Whether that friction is exchanged implicitly (solver/coupling/implicit_friction.hpp).
bool dp_coupling_implicit(const Params& p);

}  // namespace cytosol::harness
