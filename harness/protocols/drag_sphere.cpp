// The falling-sphere viscometer of Section 5.2.2 (Table 2, Figure 4): a
// membrane sphere dragged by a constant force through a fluid at rest in a
// closed cube with no-slip walls; terminal velocity against Stokes' v_inf.
#include <cmath>
#include <numbers>
#include <numeric>

#include "harness/measure/steady_state.hpp"
#include "harness/protocols/fluid_setup.hpp"
#include "harness/protocols/registry.hpp"
#include "harness/protocols/cell_setup.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/external/point_loads.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {
namespace {

PointOutcome run(const Params& p, Progress& progress) {
  const double L = p.num("box_um"), R = p.num("sphere_radius_um"), F = p.num("force_nN");
  const double eta = p.num("viscosity_mPas");
  FluidSetup fs = fluid_setup(p, Vec3::Constant(L), {true, true, true});
  Scene scene;
  set_box(scene, fs);
  auto& fluid = add_fluid(scene, fs);
  const Mesh mesh = sphere_mesh(p);
  const Cell sphere = add_cell(scene, p, mesh, Vec3::Constant(0.5 * L));
  std::vector<std::size_t> all_nodes(mesh.nodes.size());
  std::iota(all_nodes.begin(), all_nodes.end(), std::size_t{0});
  auto& loads = scene.add(std::make_unique<PointLoads>());
  loads.add({sphere.set, all_nodes, Vec3(F, 0, 0)});
  scene.add(std::make_unique<FrictionCoupling>(fluid, fs.units)).couple(sphere.set, sphere.gamma);
  scene.check_time_step();

  const PointSet& nodes = scene.world.points[sphere.set];
  auto velocity = [&] {
    double v = 0;
    for (const auto& vi : nodes.v) v += vi.x();
    return v / nodes.size();
  };
  std::vector<double> t_us, v_mm_s;
  auto probe = [&] {
    const double v = velocity();
    t_us.push_back(scene.world.time_us());
    v_mm_s.push_back(v * 1e3);
    return v;
  };
  const Vec3 x0 = node_centroid(nodes.x);
  const auto ss = run_to_steady(scene, probe, p.integer("check_every"), p.num("steady_tol"),
                                p.integer("min_steps"), p.integer("max_steps"), progress);
  const double v_term = velocity(), v_inf = F / (6.0 * std::numbers::pi * eta * R);
  PointOutcome out;
  out.effects = scene.effect_names();
  out.steps = ss.steps;
  out.fluid_node_updates = double(fluid.nodes()) * ss.steps;
  out.by_effect_s = scene.cost_by_effect_s();
  out.measured["terminal_velocity_mm_s"] = v_term * 1e3;
  out.measured["v_inf_mm_s"] = v_inf * 1e3;
  out.measured["boundary_effect_pct"] = 100.0 * (v_term - v_inf) / v_inf;
  out.measured["R_over_L"] = R / L;
  out.measured["coupling_gamma_fg_us"] = sphere.gamma;
  out.measured["mean_edge_um"] = sphere.mean_edge_um;
  out.measured["displacement_um"] = (node_centroid(nodes.x) - x0).norm();
  out.measured["reynolds"] = p.num("density_fg_um3") * v_term * 2 * R / eta;
  out.measured["converged"] = ss.converged ? 1.0 : 0.0;
  out.measured["steady_change_rel"] = ss.change_rel;
  out.series = {{"t_us", t_us}, {"v_mm_s", v_mm_s}};
  return out;
}

}  // namespace

ProtocolSpec drag_sphere_protocol() {
  ProtocolSpec s;
  s.name = "drag_sphere";
  s.doc = "Falling-sphere viscometer (Section 5.2.2, Table 2, Figure 4): a membrane sphere dragged "
          "by a force through fluid at rest in a closed cube; terminal velocity against Stokes.";
  s.parameters = concat(concat(concat(fluid_parameters(), sphere_parameters()),
                               membrane_parameters(paper_sphere_params(), "sphere")), {
      positive("box_um", "um", 50.0, "cube side L (walls on all faces)", 1e4),
      positive("force_nN", "nN", 0.4, "drag force on the sphere, shared by its nodes", 1e3),
      integer("check_every", 1000, "steps between probes of the sphere velocity", 1, 1e7),
      positive("steady_tol", "", 1e-4, "relative change per probe that counts as terminal", 1.0),
      integer("min_steps", 5000, "steps before the steady test may stop the run", 0, 1e9),
      integer("max_steps", 400000, "the run stops here if not yet terminal", 1, 1e10),
  });
  s.required_effects = {"fluid", "walls", "membrane", "coupling", "external"};
  s.measures = {
      {"terminal_velocity_mm_s", "mm/s", "mean node velocity along the force at the end"},
      {"v_inf_mm_s", "mm/s", "Stokes: F / (6 pi eta R)"},
      {"boundary_effect_pct", "%", "100 (v_term - v_inf) / v_inf (Eq. 6)"},
      {"R_over_L", "", "sphere radius over box side"},
      {"coupling_gamma_fg_us", "nN s/m", "IB-DC friction per node used"},
      {"mean_edge_um", "um", "mean edge of the sphere mesh"},
      {"displacement_um", "um", "distance the sphere travelled"},
      {"reynolds", "", "rho v 2R / eta"},
      {"converged", "", "1 when the terminal-velocity criterion was met"},
      {"steady_change_rel", "", "relative change of v over the last probe interval"},
  };
  s.run = run;
  return s;
}

}  // namespace cytosol::harness
