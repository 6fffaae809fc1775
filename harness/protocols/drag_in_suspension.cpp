// The falling-sphere viscometer of Section 5.2.2 in a DP suspension (Table 4): the Stokes
// sweep's dragged sphere (drag_setup.hpp) in a walled cube filled with DPs at phi, kept
// outside the sphere by the outer F*_soft (Table A4) and off the walls by the mirror-image
// repulsion. Viscosity from Stokes' law with the boundary-corrected terminal velocity; the
// correction comes from the same sphere in the same box without DPs, run first at the same
// grid, L and R (its v / v_inf is the correction at this R / L, exactly).
#include <algorithm>
#include <cmath>

#include "harness/measure/averaging_window.hpp"
#include "harness/measure/block_mean.hpp"
#include "harness/measure/boundary_correction.hpp"
#include "harness/measure/fluid_at_points.hpp"
#include "harness/measure/pole_shear_rate.hpp"
#include "harness/measure/suspension_near_sphere.hpp"
#include "harness/protocols/drag_setup.hpp"
#include "harness/protocols/registry.hpp"
#include "harness/sampled_loop.hpp"
#include "harness/snapshot/snapshot_series.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol::harness {
namespace {

// The same sphere in the same box without DPs, to terminal velocity: the boundary correction
// at this R / L, exactly (drag_in_empty_box).
json empty_box(const Params& p, Progress& progress) {
  const EmptyBoxDrag e = drag_in_empty_box(p, progress);
  return {{"v_term_um_us", e.v_term_um_us},
          {"u_term_um_us", e.u_term_um_us},
          {"v_inf_um_us", e.v_inf_um_us},
          {"converged", e.steady.converged},
          {"cost", e.cost}};
}

// What the suspension's sampling carries from one sample to the next. The empty box's outcome
// rides along, so that a run resumed in the suspension does not run the empty box again.
struct Suspension {
  json empty_box;
  double x_start_um = 0;
  std::size_t leaks = 0;                 // the most DPs inside the sphere at any sample
  std::vector<double> t_us, v_mm_s;      // every sample: the approach to terminal velocity
  std::vector<double> v, u, shear, lag;  // the window's samples
  std::vector<double> density;  // the DP density against the distance from the surface, summed
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(Suspension, empty_box, x_start_um, leaks, t_us, v_mm_s, v, u,
                                 shear, lag, density)
};

// Samples the sphere in the suspension every sample_every steps over the warmup and the window.
void sample_suspension(Scene& scene, const DraggedSphere& d, const SphereInSuspension& dps,
                       const Params& p, Progress& progress, Suspension& st) {
  const PointSet& nodes = scene.world.points[d.sphere.set];
  const double R = p.num("sphere_radius_um"), bin_um = p.num("near_sphere_bin_um");
  const AveragingWindow w = averaging_window(p);
  SampledLoop loop(scene, progress, "suspension", st);
  loop.run((w.warmup + w.average + w.every - 1) / w.every, w.every, [&](std::int64_t i) {
    st.leaks = std::max(st.leaks, dps.confinement->leaks(scene.world));
    st.t_us.push_back(scene.world.time_us());
    st.v_mm_s.push_back(mean_velocity_x(nodes) * 1e3);
    if ((i + 1) * w.every <= w.warmup) return;
    const Vec3 centre = node_centroid(nodes.x);
    const PointSet& dp = scene.world.points[dps.dp_set];
    st.v.push_back(mean_velocity_x(nodes));
    st.u.push_back(mean_fluid_velocity_x(*d.fluid, d.fluid_setup.units, nodes.x));
    st.shear.push_back(pole_shear_rate_per_us(*d.fluid, d.fluid_setup.units, centre, R,
                                              p.num("pole_from_um"), p.num("pole_to_um")));
    st.lag.push_back(
        dp_lag_near_sphere(*d.fluid, d.fluid_setup.units, dp, centre, R, p.num("near_sphere_um")));
    const auto bins = int(st.density.size());
    const auto now = dp_density_near_sphere(dp, centre, R, bin_um, bins, dps.n_per_um3);
    for (int b = 0; b < bins; ++b) st.density[b] += now[b];
  });
}

// Viscosity from Stokes' law with the boundary-corrected velocity, and what says whether the
// window was terminal and how the DPs moved.
PointOutcome measure(const Scene& scene, const DraggedSphere& d, const SphereInSuspension& dps,
                     const Params& p, Suspension& st) {
  const double L = p.num("box_um"), R = p.num("sphere_radius_um"), F = p.num("force_nN");
  const int blocks = p.integer("blocks");
  const PointSet& nodes = scene.world.points[d.sphere.set];
  const json& empty = st.empty_box;
  const std::vector<double>& v = st.v;
  // The boundary correction at this R / L: the empty box at the same grid, L and R, read with
  // the same velocity (the nodes', or the fluid's at the nodes) as the suspension.
  const double v_inf = empty.at("v_inf_um_us").get<double>();
  auto correction_from = [&](double empty_box_um_us) {
    return fit_boundary_correction({R / L}, {empty_box_um_us / v_inf});
  };
  const double v_term = empty.at("v_term_um_us").get<double>();
  const BoundaryCorrection correction = correction_from(v_term);
  // The sphere travels towards the +x wall; a velocity still falling over the window
  // (the suspension's start-up, or DPs jamming ahead of the pole) is not terminal.
  const auto [v_first, v_second] = half_means(v);
  const double x_end_um = node_centroid(nodes.x).x();
  const auto [v_mean, v_err] = block_mean(v, blocks);
  const auto [shear_mean, shear_err] = block_mean(st.shear, blocks);
  const auto [lag_mean, lag_err] = block_mean(st.lag, blocks);
  const double v_corr = corrected_velocity(correction, v_mean, R / L);
  const double eta = stokes_viscosity_mPas(F, R, v_corr);
  // The same viscometer read with the fluid's velocity at the nodes in both boxes: without the
  // slip F_fluid / (N gamma) that the finite coupling adds to the nodes' velocity, and that
  // does not scale with the medium's viscosity as the rest of the velocity does.
  const double u_term = empty.at("u_term_um_us").get<double>();
  const double u_mean = block_mean(st.u, blocks).first;
  const double u_corr = corrected_velocity(correction_from(u_term), u_mean, R / L);
  const std::size_t n_dp = scene.world.points[dps.dp_set].size();

  PointOutcome out;
  out.cost.add(scene);
  out.cost.add(empty.at("cost").get<PointCost>());
  out.measured["viscosity_mPas"] = eta;
  out.measured["viscosity_mPas_stderr"] = eta * v_err / v_mean;
  out.measured["relative_viscosity"] = eta / p.num("viscosity_mPas");
  out.measured["viscosity_fluid_velocity_mPas"] = stokes_viscosity_mPas(F, R, u_corr);
  out.measured["viscosity_uncorrected_mPas"] = stokes_viscosity_mPas(F, R, v_mean);
  out.measured["velocity_mm_s"] = v_mean * 1e3;
  out.measured["velocity_corrected_mm_s"] = v_corr * 1e3;
  out.measured["velocity_drift_rel"] = (v_second - v_first) / v_mean;
  out.measured["travel_um"] = x_end_um - st.x_start_um;
  out.measured["pole_to_wall_um"] = L - R - x_end_um;
  out.measured["empty_box_velocity_mm_s"] = v_term * 1e3;
  out.measured["slip_mm_s"] = (v_mean - u_mean) * 1e3;
  out.measured["empty_box_slip_mm_s"] = (v_term - u_term) * 1e3;
  out.measured["coupling_force_share"] = coupling_force_share(d.sphere, v_mean - u_mean, F);
  out.measured["empty_box_converged"] = empty.at("converged").get<bool>() ? 1.0 : 0.0;
  out.measured["velocity_ratio"] = velocity_ratio(correction, R / L);
  out.measured["correction_a"] = correction.a;
  out.measured["R_over_L"] = R / L;
  out.measured["shear_rate_s"] = shear_mean * 1e6;
  out.measured["shear_rate_s_stderr"] = shear_err * 1e6;
  out.measured["shear_rate_gap_s"] = v_corr / (0.5 * L - R) * 1e6;
  out.measured["dp_lag"] = lag_mean;
  out.measured["dp_lag_stderr"] = lag_err;
  out.measured["leaks"] = double(st.leaks);
  out.measured["n_particles"] = double(n_dp);
  out.measured["phi_suspension"] = dps.phi;
  out.measured["relax_iterations"] = dps.relaxed.iterations;
  out.measured["relax_converged"] = dps.relaxed.converged ? 1.0 : 0.0;
  out.measured["coupling_gamma_pg_us"] = d.sphere.gamma;
  out.measured["dp_coupling_gamma_pg_us"] = dps.dp_gamma_pg_us;
  std::vector<double> s_um;
  for (std::size_t i = 0; i < st.density.size(); ++i)
    s_um.push_back((double(i) + 0.5) * p.num("near_sphere_bin_um"));
  for (double& n : st.density) n /= double(v.size());
  out.series = {{"t_us", st.t_us},
                {"v_mm_s", st.v_mm_s},
                {"near_sphere_s_um", s_um},
                {"dp_density_rel", st.density}};
  return out;
}

PointOutcome run(const Params& p, Progress& progress) {
  // Checked before the empty box runs: the window's samples fill the blocks and two halves.
  const std::int64_t samples = p.integer("average_steps") / p.integer("sample_every");
  const int blocks = p.integer("blocks");
  if (samples < std::max(2, blocks))
    throw BadInput("average_steps / sample_every leaves " + std::to_string(samples) +
                   " samples in the window, fewer than blocks = " + std::to_string(blocks) +
                   " (and 2): lengthen average_steps or shorten sample_every");
  Suspension st;
  if (progress.checkpoint().pending_stage() != "suspension") st.empty_box = empty_box(p, progress);

  Scene scene;
  DraggedSphere d = add_dragged_sphere(scene, p);
  const SphereInSuspension dps = add_suspension_around_sphere(scene, d, p);
  progress.snapshots().watch(scene, d.fluid_setup.units);
  progress.snapshots().moment(scene, "seeded");
  const PointSet& nodes = scene.world.points[d.sphere.set];
  st.x_start_um = node_centroid(nodes.x).x();
  st.leaks = dps.confinement->leaks(scene.world);
  const double bin_um = p.num("near_sphere_bin_um");
  st.density.assign(std::max(1, int(std::lround(p.num("near_sphere_um") / bin_um))), 0.0);
  sample_suspension(scene, d, dps, p, progress, st);
  progress.snapshots().moment(scene,
                              "end");  // the window's last sample: the sphere at terminal velocity
  return measure(scene, d, dps, p, st);
}

}  // namespace

ProtocolSpec drag_in_suspension_protocol() {
  ProtocolSpec s;
  s.name = "drag_in_suspension";
  s.doc =
      "Falling-sphere viscometer in a DP suspension (Section 5.2.2, Table 4): the dragged "
      "sphere in a walled cube of DPs kept outside it by the outer F*_soft (Table A4); "
      "viscosity from Stokes' law with the velocity corrected by the same box without DPs; "
      "shear rate from the velocity gradient at the poles.";
  s.parameters = concat(
      {drag_in_empty_box_parameters(),
       suspension_parameters(),
       averaging_parameters({.warmup_steps = 5000,
                             .average_steps = 10000,
                             .min_average_steps = 1,
                             .sample_every = 100,
                             .sampled = "velocity and shear",
                             .blocks = 10}),
       {
           positive("near_sphere_um", "um", 3.0,
                    "DPs within this of the surface give dp_lag and the density profile", 1e3),
           positive("near_sphere_bin_um", "um", 0.25, "shell width of the density profile", 1e3),
           number("pole_from_um", "um", 1.0, "shear-rate window beyond the surface: start", 0, 1e3),
           positive("pole_to_um", "um", 3.0, "shear-rate window beyond the surface: end", 1e3),
       }});
  s.required_effects = {"fluid", "membrane", "particles", "confinement", "coupling", "point_loads"};
  s.measures = {
      {"viscosity_mPas", "mPa s", "F / (6 pi R v_corrected) (Eq. 5)"},
      {"relative_viscosity", "", "viscosity over the fluid's"},
      {"viscosity_fluid_velocity_mPas", "mPa s",
       "F / (6 pi R u_corrected), u the fluid's x-velocity at the nodes, corrected by the empty "
       "box's u / v_inf: the viscometer without the coupling's slip"},
      {"viscosity_uncorrected_mPas", "mPa s", "F / (6 pi R v), the box's walls not corrected for"},
      {"velocity_mm_s", "mm/s", "sphere velocity along the force, mean over the averaging"},
      {"velocity_corrected_mm_s", "mm/s", "that velocity over the empty box's v_term / v_inf"},
      {"velocity_drift_rel", "",
       "mean velocity of the averaging window's second half minus its first half's, over the mean: "
       "near 0 when terminal"},
      {"travel_um", "um",
       "the sphere centroid's travel along the force over the run in the suspension"},
      {"pole_to_wall_um", "um", "gap from the sphere's front pole to the +x wall at the end"},
      {"empty_box_velocity_mm_s", "mm/s", "terminal velocity in the same box without DPs"},
      {"slip_mm_s", "mm/s",
       "the nodes' velocity minus the fluid's at the nodes, mean over the averaging "
       "(harness/measure/fluid_at_points.hpp)"},
      {"empty_box_slip_mm_s", "mm/s", "the same in the empty box at its end: F / (N gamma)"},
      {"coupling_force_share", "",
       "N gamma slip / F: the share of the drag the coupling carries into the fluid; the DPs the "
       "nodes push carry the rest"},
      {"empty_box_converged", "", "1 when the empty box met the terminal-velocity criterion"},
      {"velocity_ratio", "", "the empty box's v_term / v_inf: the boundary correction at R/L"},
      {"correction_a", "", "a of v/v_inf = 1 - a R/L at this R/L"},
      {"R_over_L", "", "sphere radius over box side"},
      {"shear_rate_s", "1/s",
       "-du_x/ds beyond the four poles (harness/measure/pole_shear_rate.hpp)"},
      {"shear_rate_gap_s", "1/s", "v_corrected / (L/2 - R): the mean gradient from pole to wall"},
      {"dp_lag", "",
       "1 - (DPs' x-velocity) / (fluid's at the DPs), within near_sphere_um of the surface: 0 when "
       "they follow the fluid (harness/measure/suspension_near_sphere.hpp)"},
      {"leaks", "", "most DPs inside the sphere at any sample (outer confinement)"},
      {"n_particles", "", "DPs in the box"},
      {"phi_suspension", "", "DP volume over the box volume outside the sphere"},
      {"relax_iterations", "",
       "iterations of the seeding's relaxation (0: read from seeding_file)"},
      {"relax_converged", "",
       "1 when the relaxation reached force balance (0 for a seeding read from seeding_file)"},
      {"coupling_gamma_pg_us", "nN s/m", "IB-DC friction per sphere node"},
      {"dp_coupling_gamma_pg_us", "nN s/m", "DP-fluid friction"},
  };
  s.run = run;
  s.snapshots = true;
  return s;
}

}  // namespace cytosol::harness
