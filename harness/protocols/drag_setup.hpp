#pragma once
// The dragged sphere of Section 5.2.2 as a scene part, shared by the Stokes sweep
// (drag_sphere.cpp) and the sphere in a DP suspension (drag_in_suspension.cpp): a cube of side
// box_um with no-slip walls on every face, the sphere (cell_setup's mesh and Table A2 moduli)
// at its centre, the drag force along +x shared by its nodes, IB-DC coupled to the fluid.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "harness/measure/steady_state.hpp"
#include "harness/protocols/cell_setup.hpp"
#include "harness/protocols/fluid_setup.hpp"
#include "solver/confinement/confinement_effect.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/particles/seeding.hpp"

namespace cytosol::harness {

// box_um, force_nN.
std::vector<KeySpec> drag_parameters();
// The steady-state keys (steady_state.hpp) of the empty-box sphere: when it is terminal.
std::vector<KeySpec> terminal_velocity_parameters();
// Everything drag_in_empty_box reads: the fluid, the sphere and its membrane (Table A2's
// sphere), drag_parameters and terminal_velocity_parameters.
std::vector<KeySpec> drag_in_empty_box_parameters();

struct DraggedSphere {
  FluidSetup fluid_setup;
  Fluid* fluid = nullptr;
  Mesh mesh;
  Cell sphere;
  FrictionCoupling* coupling = nullptr;  // more point sets may be coupled to it
};

// Adds the box, the fluid, the sphere, its load and its coupling to an empty scene.
DraggedSphere add_dragged_sphere(Scene& scene, const Params& p);

// The sphere in a DP suspension (Table 4): dp_setup's DPs filling the box around the sphere,
// seeded as Section 4 seeds a cell with the sphere as the obstacle. About
// N = phi (L^3 - 4/3 pi R^3) / v_DP seeds uniform in the box beyond R + c* of the sphere's
// centre (closer, a seed would start inside the outer F* barrier or inside the sphere), then
// particles::relax as in a box of DPs (Table A3 soft sphere, mirror walls) plus the outer F*
// (Table A4) of the sphere's nodes, held. Adds the particles effect (DP pairs and walls), the
// outer confinement, and the DPs to the sphere's coupling.
// dp_setup's keys (Table 4's defaults: phi 0.5, r_h 0.5 um, gamma_DPD 3),
// relax_max_iterations and seeding_file (the relaxed seeding kept, dp_setup.hpp).
std::vector<KeySpec> suspension_parameters();
struct SphereInSuspension {
  std::size_t dp_set = 0;
  particles::RelaxResult relaxed;
  confinement::ConfinementEffect* confinement = nullptr;
  double dp_gamma_pg_us = 0.0;
  double phi = 0.0;        // DP volume over the box volume outside the sphere
  double n_per_um3 = 0.0;  // DPs per volume outside the sphere
};
SphereInSuspension add_suspension_around_sphere(Scene& scene, DraggedSphere& sphere,
                                                const Params& p);

// The mean x-velocity of the nodes, um/us: the sphere's velocity along the force.
double mean_velocity_x(const PointSet& nodes);

// The share of the drag force the sphere's coupling carries into the fluid, N gamma (v - u) / F
// with v - u the nodes' mean slip through the fluid (um/us): 1 for a terminal sphere in plain
// fluid; in a suspension the DPs pushed by the nodes carry the rest.
double coupling_force_share(const Cell& sphere, double slip_um_us, double force_nN);

// The Stokes sweep's experiment: the sphere in the box without particles, run until its
// velocity is terminal (terminal_velocity_parameters).
struct EmptyBoxDrag {
  double v_term_um_us = 0.0;
  double v_inf_um_us = 0.0;   // Stokes, F / (6 pi eta R)
  double u_term_um_us = 0.0;  // the fluid's at the nodes (fluid_at_points.hpp) at the end
  SteadyState steady;
  Cell sphere;
  double displacement_um = 0.0;
  std::vector<double> t_us, v_mm_s;  // the approach to v_term
  PointCost cost;
};
EmptyBoxDrag drag_in_empty_box(const Params& p, Progress& progress);

}  // namespace cytosol::harness
