// The mirrored Couette viscometer of Section 5.2.1 (Figure 2a): stationary
// no-slip walls at z = 0 and z = H, a force in x on the mid-plane layer of
// fluid nodes, and two mirrored linear profiles at steady state. The estimator
// and its derivation are in harness/measure/couette.hpp.
#include <cmath>

#include "harness/measure/couette.hpp"
#include "harness/measure/line_fit.hpp"
#include "harness/measure/steady_state.hpp"
#include "harness/protocols/fluid_setup.hpp"
#include "harness/protocols/registry.hpp"
#include "solver/external/layer_force.hpp"
#include "solver/scene/scene.hpp"
#include "solver/scene/warnings.hpp"

namespace cytosol::harness {
namespace {

PointOutcome run(const Params& p, Progress& progress) {
  const double H = p.num("channel_height_um"), W = p.num("width_um");
  FluidSetup fs = fluid_setup(p, Vec3(W, W, H), {false, false, true});
  const int nz = fs.params.n[2];
  if (nz % 2 == 0)
    throw BadInput(
        "channel_height_um must be an odd number of grid cells, so one node layer sits on the "
        "mid-plane");
  const LatticeUnits& u = fs.units;
  const double sigma = p.num("layer_stress_Pa") / kPa_per_sim_stress;  // nN/um^2
  const double f_density = sigma / u.agrid_um;                         // over one layer, nN/um^3
  const int mid = nz / 2;

  Scene scene;
  set_box(scene, fs);
  auto& fluid = add_fluid(scene, fs);
  scene.add(std::make_unique<LayerForce>(fluid, 2, mid,
                                         Vec3(u.force_density_to_lattice(f_density), 0, 0)));
  const double h = 0.5 * H, eta0 = p.num("viscosity_mPas");
  // The build knows the flow it drives: the analytic mid-plane velocity sigma h / (2 eta).
  const std::string fast = mach_warning(u.velocity_to_lattice(sigma * h / (2 * eta0)),
                                        "the analytic mid-plane velocity");
  if (!fast.empty()) warn("mirrored_couette: " + fast);

  auto u_mid = [&] { return fluid.velocity(0, 0, mid).x(); };
  const auto ss =
      run_to_steady(scene, u_mid, steady_criterion(p), progress, SteadyCheckpoint("steady"));

  const double u_mid_um_us = u.velocity_from_lattice(u_mid());
  PointOutcome out;
  out.cost.add(scene);

  std::vector<double> z_um, u_mm_s, u_exact, z_lower, u_lower;
  double worst = 0;
  for (int k = 0; k < nz; ++k) {
    const double z = (k + 0.5) * u.agrid_um, dist = std::min(z, H - z);
    const double uk = u.velocity_from_lattice(fluid.velocity(0, 0, k).x());
    const double exact = sigma / (2 * eta0) * dist;
    z_um.push_back(z);
    u_mm_s.push_back(uk * 1e3);
    u_exact.push_back(exact * 1e3);
    worst = std::max(worst, std::abs(uk - exact));
    if (k < mid) z_lower.push_back(z), u_lower.push_back(uk);
  }
  const double shear_rate_per_us = u_mid_um_us / h;
  out.measured["viscosity_mPas"] = couette_viscosity(sigma, h, u_mid_um_us, u.agrid_um);
  out.measured["shear_rate_s"] = shear_rate_per_us * 1e6;
  if (z_lower.size() >= 2) {
    const LineFit fit = fit_line(z_lower, u_lower);
    out.measured["viscosity_fit_mPas"] = couette_viscosity_from_slope(sigma, fit.slope);
    out.measured["shear_rate_fit_s"] = fit.slope * 1e6;
  }
  out.measured["viscosity_error_rel"] =
      std::abs(couette_viscosity(sigma, h, u_mid_um_us, u.agrid_um) - eta0) / eta0;
  out.measured["profile_error_rel"] = worst / std::abs(sigma / (2 * eta0) * h);
  out.measured["tau"] = fs.params.tau;
  out.measured["converged"] = ss.converged ? 1.0 : 0.0;
  out.measured["steady_change_rel"] = ss.change_rel;
  out.measured["mach"] = std::abs(u.velocity_to_lattice(u_mid_um_us)) * std::sqrt(3.0);
  out.series = {{"z_um", z_um}, {"u_mm_s", u_mm_s}, {"u_analytic_mm_s", u_exact}};
  return out;
}

}  // namespace

ProtocolSpec mirrored_couette_protocol() {
  ProtocolSpec s;
  s.name = "mirrored_couette";
  s.doc =
      "Mirrored Couette viscometer (Section 5.2.1, Figure 2): walls at z = 0 and z = H, a force "
      "in x on the mid-plane layer; viscosity from the force per area and the shear rate u/h.";
  s.parameters = concat(
      {fluid_parameters(),
       {
           positive("channel_height_um", "um", 21.0, "H, wall to wall; an odd number of grid cells",
                    1e4),
           positive("width_um", "um", 4.0, "periodic extent in x and y", 1e4),
           positive("layer_stress_Pa", "Pa", 0.168, "force per area on the mid-plane layer", 1e3),
       },
       steady_parameters({.probe = "u_mid",
                          .check_every = 500,
                          .steady_tol = 1e-7,
                          .steady_halfway_tol = std::nullopt,
                          .min_steps = std::nullopt,
                          .max_steps = 200000})});
  s.required_effects = {"fluid", "layer_force"};
  s.measures = {
      {"viscosity_mPas", "mPa s", "sigma (h - agrid/4) / (2 u_mid), harness/measure/couette.hpp"},
      {"shear_rate_s", "1/s", "u_mid / h"},
      {"viscosity_fit_mPas", "mPa s", "from the slope of a line fitted to the lower half",
       "two or more layers below the mid-plane"},
      {"shear_rate_fit_s", "1/s", "slope of the fitted line",
       "two or more layers below the mid-plane"},
      {"viscosity_error_rel", "", "abs(eta - eta_fluid) / eta_fluid"},
      {"profile_error_rel", "", "largest deviation from the analytic profile over u_mid"},
      {"tau", "", "relaxation time in lattice units"},
      {"converged", "", "1 when the steady-state criterion was met"},
      {"steady_change_rel", "", "relative change of u_mid over the last probe interval"},
      {"mach", "", "lattice Mach number at the mid-plane"},
  };
  s.run = run;
  return s;
}

}  // namespace cytosol::harness
