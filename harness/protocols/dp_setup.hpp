#pragma once
// A DP suspension as a scene part, shared by the protocols with DPs (the parallel
// plates, the drag in a suspension, the cytosol of the RBC): the parameters of
// Section 4 and Table A3, the point set, the pair forces and the DP-fluid friction.
#include <string>
#include <vector>

#include "harness/protocol.hpp"
#include "solver/core/points.hpp"
#include "solver/particles/particle_effect.hpp"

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
  double coupling_fg_us = 0.5;  // nN s/m
};

// phi, r_h_um, gamma_dpd, conservative, conservative_without_dpd, dp_mass_fg,
// dp_coupling_rule, dp_coupling_fg_us, dp_coupling_exchange, seed.
std::vector<KeySpec> dp_parameters(const DpDefaults& defaults);

// A point set "dps" at the seeded positions, at rest, with the case's DP mass.
PointSet make_dp_set(const std::vector<Vec3>& x_um, const Params& p);

// The pair forces: `conservative` with DPD when gamma_dpd > 0, else
// `conservative_without_dpd` (Figure 5 uses the soft sphere for gamma_dpd = 0).
particles::ParticleParams dp_particles(const Params& p);

// DP-fluid friction, fg/us: Stokes' 6 pi eta r_h, or the case's fixed value.
double dp_coupling_gamma(const Params& p);
// Whether that friction is exchanged implicitly (solver/coupling/implicit_friction.hpp).
bool dp_coupling_implicit(const Params& p);

}  // namespace cytosol::harness
