#include "harness/protocols/drag_setup.hpp"

#include <cmath>
#include <numeric>

#include "harness/measure/boundary_correction.hpp"
#include "harness/measure/fluid_at_points.hpp"
#include "harness/protocols/dp_setup.hpp"
#include "solver/confinement/node_repulsion.hpp"
#include "solver/core/ball.hpp"
#include "solver/external/point_loads.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol::harness {

std::vector<KeySpec> drag_parameters() {
  return {
      positive("box_um", "um", 50.0, "cube side L (walls on all faces)", 1e4),
      positive("force_nN", "nN", 0.4, "drag force on the sphere, shared by its nodes", 1e3),
  };
}

std::vector<KeySpec> terminal_velocity_parameters() {
  return steady_parameters({.probe = "the sphere's velocity",
                            .check_every = 1000,
                            .steady_tol = 1e-4,
                            .steady_halfway_tol = std::nullopt,
                            .min_steps = 5000,
                            .max_steps = 400000});
}

std::vector<KeySpec> drag_in_empty_box_parameters() {
  return concat({fluid_parameters(), sphere_parameters(),
                 membrane_parameters(paper_sphere_params(), "sphere"), drag_parameters(),
                 terminal_velocity_parameters()});
}

std::vector<KeySpec> suspension_parameters() {
  return concat({dp_parameters({.phi = 0.5, .r_h_um = 0.5, .gamma_dpd = 3.0}),
                 {integer("relax_max_iterations", 20000, "cap on the seeding's relaxation", 0, 1e9),
                  positive("outer_c_star_r_h", "r_h", confinement::outer_confinement(1.0).c_star_um,
                           "cutoff c* of the outer DP-sphere repulsion in units of r_h (Table A4: "
                           "1.25): the DP-free layer around the sphere; the sphere's edge rule "
                           "bounds it below",
                           100.0),
                  number("outer_gamma_dpd", "nN s/m", 0.0,
                         "DPD dissipation between each DP and the sphere's nodes within "
                         "outer_c_dpd_r_h: the sphere's tangential grip on the DPs, beyond the "
                         "paper (Table A4's F*_soft is central; 0 is the paper's model)",
                         0.0, 1e3),
                  number("outer_c_dpd_r_h", "r_h", 2.0,
                         "cutoff of that dissipation in units of r_h: the DP pairs' c_DPD = 2 r_h, "
                         "so a node grips the DPs a DP there would (0 takes the outer c*)",
                         0.0, 100.0),
                  seeding_file_parameter()}});
}

DraggedSphere add_dragged_sphere(Scene& scene, const Params& p) {
  const double L = p.num("box_um");
  DraggedSphere d{.fluid_setup = fluid_setup(p, Vec3::Constant(L), {true, true, true}),
                  .fluid = nullptr,
                  .mesh = sphere_mesh(p),
                  .sphere = {},
                  .coupling = nullptr};
  set_box(scene, d.fluid_setup);
  d.fluid = &add_fluid(scene, d.fluid_setup);
  d.sphere = add_cell(scene, p, d.mesh, Vec3::Constant(0.5 * L));
  std::vector<std::size_t> all_nodes(d.mesh.nodes.size());
  std::iota(all_nodes.begin(), all_nodes.end(), std::size_t{0});
  scene.add(std::make_unique<PointLoads>())
      .add({d.sphere.set, all_nodes, Vec3(p.num("force_nN"), 0, 0)});
  d.coupling = &scene.add(std::make_unique<FrictionCoupling>(*d.fluid, d.fluid_setup.units));
  d.coupling->couple(d.sphere.set, d.sphere.gamma);
  return d;
}

namespace {

// The seeding of add_suspension_around_sphere (see the header), relaxed in place.
std::vector<Vec3> seed_around_sphere(const Domain& box, const PointSet& sphere,
                                     const confinement::ConfinementParams& outer, const Params& p,
                                     particles::RelaxResult& relaxed) {
  const double r_h = p.num("r_h_um"), R = p.num("sphere_radius_um"), c_star = outer.c_star_um;
  const Vec3 centre = node_centroid(sphere.x);
  const double n_target =
      double(particles::particle_count(p.num("phi"), box.volume_um3() - ball_volume(R), r_h));
  const auto drawn = static_cast<std::size_t>(
      std::llround(n_target * box.volume_um3() / (box.volume_um3() - ball_volume(R + c_star))));
  std::vector<Vec3> x;
  for (const Vec3& s : particles::seed_uniform(box, drawn, std::uint64_t(p.integer("seed"))))
    if ((s - centre).norm() > R + c_star) x.push_back(s);

  confinement::ContactList near;
  const particles::SoftSphere force = outer.force();
  particles::RelaxParams relax = particles::paper_relaxation(r_h);
  relax.max_iterations = p.integer("relax_max_iterations");
  relax.extra_forces = [&](std::span<const Vec3> xs, std::span<Vec3> f) {
    near.update(sphere.x, box, xs, c_star);
    confinement::add_node_repulsion(force, near, sphere.x, box, xs, f, {}, 0.0);
  };
  relaxed = particles::relax(box, x, relax);
  return x;
}

}  // namespace

SphereInSuspension add_suspension_around_sphere(Scene& scene, DraggedSphere& d, const Params& p) {
  const double r_h = p.num("r_h_um");
  auto outer = confinement::outer_confinement(r_h);
  outer.c_star_um = p.num("outer_c_star_r_h") * r_h;
  outer.gamma_dpd = p.num("outer_gamma_dpd");
  outer.c_dpd_um = p.num("outer_c_dpd_r_h") * r_h;
  SphereInSuspension s;
  s.dp_set = scene.world.points.size();
  const particles::Seeding seeding = saved_or_seeded(p, outer.c_star_um, [&] {
    return particles::Seeding{
        .r_h_um = r_h,
        .phi = p.num("phi"),
        .box = scene.world.domain,
        .seed = static_cast<std::uint64_t>(p.integer("seed")),
        .c_star_um = outer.c_star_um,
        .x = seed_around_sphere(scene.world.domain, scene.world.points[d.sphere.set], outer, p,
                                s.relaxed)};
  });
  scene.world.points.push_back(make_dp_set(seeding.x, p));
  scene.add(std::make_unique<particles::ParticleEffect>(s.dp_set, dp_particles(p)));
  s.confinement = &scene.add(
      std::make_unique<confinement::ConfinementEffect>(s.dp_set, d.sphere.set, d.mesh, 1, outer));
  s.dp_gamma_pg_us = dp_coupling_gamma(p);
  d.coupling->couple(s.dp_set, s.dp_gamma_pg_us, dp_coupling_implicit(p));
  const double R = p.num("sphere_radius_um");
  const double n = double(scene.world.points[s.dp_set].size()),
               outside_um3 = scene.world.domain.volume_um3() - ball_volume(R);
  s.n_per_um3 = n / outside_um3;
  s.phi = n * ball_volume(r_h) / outside_um3;
  return s;
}

double mean_velocity_x(const PointSet& nodes) {
  double v = 0;
  for (const auto& vi : nodes.v) v += vi.x();
  return v / nodes.size();
}

double coupling_force_share(const Cell& sphere, double slip_um_us, double force_nN) {
  return double(sphere.nodes) * sphere.gamma * slip_um_us / force_nN;
}

EmptyBoxDrag drag_in_empty_box(const Params& p, Progress& progress) {
  Scene scene;
  const DraggedSphere d = add_dragged_sphere(scene, p);
  const PointSet& nodes = scene.world.points[d.sphere.set];
  EmptyBoxDrag out;
  auto probe = [&] {
    const double v = mean_velocity_x(nodes);
    out.t_us.push_back(scene.world.time_us());
    out.v_mm_s.push_back(v * 1e3);
    return v;
  };
  const Vec3 x0 = node_centroid(nodes.x);
  // Checkpointed with its series: the Stokes sweep's L = 200 box runs over an hour.
  auto save = [&] { return json{{"t_us", out.t_us}, {"v_mm_s", out.v_mm_s}}; };
  auto load = [&](const json& j) {
    j.at("t_us").get_to(out.t_us), j.at("v_mm_s").get_to(out.v_mm_s);
  };
  const SteadyCheckpoint checkpoint("empty_box", save, load);
  out.steady = run_to_steady(scene, probe, steady_criterion(p), progress, checkpoint);
  out.v_term_um_us = mean_velocity_x(nodes);
  out.u_term_um_us = mean_fluid_velocity_x(*d.fluid, d.fluid_setup.units, nodes.x);
  out.v_inf_um_us =
      stokes_velocity_um_us(p.num("force_nN"), p.num("viscosity_mPas"), p.num("sphere_radius_um"));
  out.sphere = d.sphere;
  out.displacement_um = (node_centroid(nodes.x) - x0).norm();
  out.cost.add(scene);
  return out;
}

}  // namespace cytosol::harness
