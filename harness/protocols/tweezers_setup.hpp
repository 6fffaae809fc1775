#pragma once
// The optical-tweezers scene of Section 6 as a scene part, shared by the protocol
// (optical_tweezers.cpp) and its whole-step benchmark (bench/rbc_step.cpp): a periodic box, the
// 1002-node RBC (cell_setup's mesh and Table A2 moduli) at its centre, optionally filled with
// DPs (cytosol_setup), equal and opposite forces on the nodes nearest each end of x, and the
// IB-DC coupling of the cell (and its DPs) to the fluid.
#include <cstddef>
#include <optional>
#include <vector>

#include "harness/protocols/cell_setup.hpp"
#include "harness/protocols/cytosol_setup.hpp"
#include "harness/protocols/fluid_setup.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/external/point_loads.hpp"

namespace cytosol::harness {

// box_x_um, box_y_um, box_z_um, force_nN, end_fraction.
std::vector<KeySpec> tweezers_parameters();
// The stretch until d_a is steady (steady_state.hpp's keys) and the release: release_us,
// release_sample_every, fit_window_us.
std::vector<KeySpec> stretch_release_parameters();

struct TweezersScene {
  FluidSetup fluid_setup;
  Fluid* fluid = nullptr;
  Mesh mesh;
  Cell cell;
  std::optional<Cytosol> dps;   // phi > 0
  PointLoads* loads = nullptr;  // groups()[0]: the +x end, [1]: the -x end
  FrictionCoupling* coupling = nullptr;
};

// Adds the box, the fluid, the cell, its DPs when phi > 0 (whatever the case's effects: phi = 0
// is Figure 6's cell without DPs; phi > 0 throws BadInput without the effects particles and
// confinement), the loads and the coupling to an empty scene.
TweezersScene add_tweezers_scene(Scene& scene, const Params& p);

}  // namespace cytosol::harness
