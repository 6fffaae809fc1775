// The parallel-plate viscometer of Section 5.2.1 filled with a DP suspension
// (Figure 2b; Tables A5, 5, 6, 7): the mirrored Couette geometry, a force in x
// on the DPs of the middle layer, stationary DPs fixed at both walls against
// slip. The viscosity is sigma / (2 slope) from the time-averaged slope of the
// bulk profile, where the stress is sigma / 2 whatever the wall and forced
// layers do; the paper's u_mid / h estimate is reported beside it
// (harness/measure/couette.hpp).
#include <cmath>

#include "harness/measure/averaging_window.hpp"
#include "harness/measure/block_mean.hpp"
#include "harness/measure/couette.hpp"
#include "harness/measure/line_fit.hpp"
#include "harness/protocols/dp_setup.hpp"
#include "harness/protocols/fluid_setup.hpp"
#include "harness/protocols/registry.hpp"
#include "harness/sampled_loop.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/external/point_loads.hpp"
#include "solver/particles/particle_effect.hpp"
#include "solver/particles/seeding.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {
namespace {

// The channel of a point: DPs seeded at phi, those within wall_layer_rh of a wall held fixed,
// those in the middle layer forced; the fluid, the pair forces, the load and the coupling.
struct Channel {
  FluidSetup fs;
  Fluid* fluid = nullptr;
  std::size_t n_fixed = 0, n_forced = 0;
  double gamma = 0;             // DP-fluid friction, pg/us
  double half_forced_um = 0;    // half the forced layer's thickness
  std::vector<double> z_fit{};  // the bulk layers of the lower half (their heights, um)
  std::vector<int> k_fit{};     // and indices
};

Channel add_channel(Scene& scene, const Params& p) {
  const double H = p.num("channel_height_um"), W = p.num("width_um"), r_h = p.num("r_h_um");
  Channel c{.fs = fluid_setup(p, Vec3(W, W, H), {false, false, true})};
  const int nz = c.fs.params.n[2];
  if (nz % 2 == 0) throw BadInput("channel_height_um must be an odd number of grid cells");
  set_box(scene, c.fs);
  // Seeding: random at phi, relaxed with the conservative forces (Section 4); or seeding_file's.
  const particles::Seeding seeding = saved_or_seeded(p, 0.0, [&] {
    return particles::run_replication(scene.world.domain, p.num("phi"),
                                      particles::paper_relaxation(r_h),
                                      static_cast<std::uint64_t>(p.integer("seed")))
        .seeding;
  });
  PointSet dps = make_dp_set(seeding.x, p);
  dps.fixed.assign(dps.size(), 0);
  const double wall_layer = p.num("wall_layer_rh") * r_h;
  c.half_forced_um = 0.5 * p.num("forced_layer_rh") * r_h;
  std::vector<std::size_t> forced;
  for (std::size_t i = 0; i < dps.size(); ++i) {
    const double z = dps.x[i].z();
    if (z < wall_layer || z > H - wall_layer)
      dps.fixed[i] = 1;
    else if (std::abs(z - 0.5 * H) < c.half_forced_um)
      forced.push_back(i);
  }
  if (forced.empty())
    throw BadInput("no DP lies in the forced middle layer; widen forced_layer_rh");
  for (auto f : dps.fixed) c.n_fixed += f;
  c.n_forced = forced.size();
  scene.world.points.push_back(std::move(dps));
  // The bulk of each half, between the fixed wall layer and the forced layer,
  // where the shear stress is sigma / 2 whatever the layers do.
  for (int k = 0; k < nz / 2; ++k) {
    const double z = (k + 0.5) * c.fs.units.agrid_um;
    if (z > wall_layer + r_h && z < 0.5 * H - c.half_forced_um - r_h)
      c.z_fit.push_back(z), c.k_fit.push_back(k);
  }
  if (c.z_fit.size() < 2)
    throw BadInput(
        "the channel has fewer than two fluid layers between the wall and forced layers");

  c.fluid = &add_fluid(scene, c.fs);
  c.gamma = dp_coupling_gamma(p);
  const double sigma = p.num("layer_stress_Pa") / kPa_per_sim_stress;  // nN/um^2
  scene.add(std::make_unique<particles::ParticleEffect>(0, dp_particles(p)));
  scene.add(std::make_unique<PointLoads>()).add({0, forced, Vec3(sigma * W * W, 0, 0)});
  scene.add(std::make_unique<FrictionCoupling>(*c.fluid, c.fs.units))
      .couple(0, c.gamma, dp_coupling_implicit(p));
  return c;
}

// What the averaging window carries from one sample to the next.
struct Window {
  std::vector<double> u_mid, slope;  // um/us, 1/us
  std::vector<double> profile;       // the mean x-velocity of each layer, um/us
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(Window, u_mid, slope, profile)
};

// The warmup, then the window's samples of the bulk slope, the mid-plane velocity and the profile.
Window sample_window(Scene& scene, const Channel& c, const Params& p, Progress& progress) {
  const AveragingWindow w = averaging_window(p);
  const LatticeUnits& u = c.fs.units;
  const int nz = c.fs.params.n[2];
  if (progress.checkpoint().pending_stage() != "window") {
    json nothing = json::object();
    SampledLoop(scene, progress, "warmup", nothing)
        .run((w.warmup + w.every - 1) / w.every, w.every, [](std::int64_t) {});
  }
  Window st{.u_mid = {}, .slope = {}, .profile = std::vector<double>(nz, 0.0)};
  SampledLoop(scene, progress, "window", st)
      .run((w.average + w.every - 1) / w.every, w.every, [&](std::int64_t) {
        const auto layers = layer_mean_ux(*c.fluid);
        std::vector<double> u_fit;
        // Mirror the upper half onto the lower one: twice the samples, same stress.
        for (int k : c.k_fit)
          u_fit.push_back(0.5 * u.velocity_from_lattice(layers[k] + layers[nz - 1 - k]));
        st.slope.push_back(fit_line(c.z_fit, u_fit).slope);
        st.u_mid.push_back(u.velocity_from_lattice(layers[nz / 2]));
        for (int k = 0; k < nz; ++k)
          st.profile[k] += u.velocity_from_lattice(layers[k]) / double(w.average / w.every);
      });
  return st;
}

// The viscosity from the bulk slope, the paper's u_mid / h beside it, and the profile.
PointOutcome measure(const Scene& scene, const Channel& c, const Params& p, const Window& st) {
  const AveragingWindow w = averaging_window(p);
  const double sigma = p.num("layer_stress_Pa") / kPa_per_sim_stress;  // nN/um^2
  const double h = 0.5 * p.num("channel_height_um");
  // This protocol has no blocks key (adding one would add a parameter to every result).
  const int blocks = 10;
  const auto [um, um_err] = block_mean(st.u_mid, blocks);
  const auto [sl, sl_err] = block_mean(st.slope, blocks);
  PointOutcome out;
  out.cost.add(scene);
  const double eta = couette_viscosity_from_slope(sigma, sl);
  out.measured["viscosity_mPas"] = eta;
  out.measured["viscosity_mPas_stderr"] = eta * sl_err / sl;
  out.measured["shear_rate_s"] = sl * 1e6;
  // A suspension sheared from rest builds its structure over a strain of order
  // 0.1-0.3 (milliseconds here), far slower than momentum crosses the channel:
  // the averaged window must lie past that, and the two halves say whether it does.
  const auto [slope_first, slope_second] = half_means(st.slope);
  out.measured["viscosity_drift_rel"] = (couette_viscosity_from_slope(sigma, slope_second) -
                                         couette_viscosity_from_slope(sigma, slope_first)) /
                                        eta;
  out.measured["bulk_strain"] = sl * p.num("dt_us") * double(w.warmup + w.average);
  out.measured["relative_viscosity"] = eta / p.num("viscosity_mPas");
  const double eta_uh = couette_viscosity(sigma, h, um, 2.0 * c.half_forced_um);
  out.measured["viscosity_uh_mPas"] = eta_uh;
  out.measured["viscosity_uh_mPas_stderr"] = eta_uh * um_err / um;
  out.measured["shear_rate_uh_s"] = um / h * 1e6;
  out.measured["n_particles"] = double(scene.world.points[0].size());
  out.measured["n_fixed"] = double(c.n_fixed);
  out.measured["n_forced"] = double(c.n_forced);
  out.measured["coupling_gamma_pg_us"] = c.gamma;
  std::vector<double> z_um, u_mm_s, u_mid_mm_s;
  for (std::size_t k = 0; k < st.profile.size(); ++k)
    z_um.push_back((double(k) + 0.5) * c.fs.units.agrid_um), u_mm_s.push_back(st.profile[k] * 1e3);
  for (double v : st.u_mid) u_mid_mm_s.push_back(v * 1e3);
  out.series = {{"z_um", z_um}, {"u_mm_s", u_mm_s}, {"u_mid_mm_s", u_mid_mm_s}};
  return out;
}

PointOutcome run(const Params& p, Progress& progress) {
  Scene scene;
  const Channel c = add_channel(scene, p);
  const Window st = sample_window(scene, c, p, progress);
  return measure(scene, c, p, st);
}

}  // namespace

ProtocolSpec parallel_plates_protocol() {
  ProtocolSpec s;
  s.name = "parallel_plates";
  s.doc =
      "Mirrored Couette filled with a DP suspension (Section 5.2.1, Figure 2b): force in x on "
      "the DPs of the middle layer, DPs fixed at the walls; viscosity from the force per area "
      "and the time-averaged shear rate of the bulk (also u_mid / h).";
  s.parameters = concat(
      {fluid_parameters(),
       dp_parameters({.phi = 0.5, .r_h_um = 0.5, .gamma_dpd = 3.0}),
       {
           positive("channel_height_um", "um", 21.0, "H, wall to wall; an odd number of grid cells",
                    1e4),
           positive("width_um", "um", 10.0, "periodic extent in x and y", 1e4),
           positive("layer_stress_Pa", "Pa", 0.5, "total force on the forced DPs per wall area",
                    1e3),
           positive("wall_layer_rh", "r_h", 2.0, "DPs this close to a wall (in r_h) are held fixed",
                    100),
           positive("forced_layer_rh", "r_h", 2.0, "thickness (in r_h) of the forced middle layer",
                    100),
           text("group", "",
                "a label that selects points in checks and figures (e.g. the paper's table); no "
                "physics"),
           seeding_file_parameter(),
       },
       averaging_parameters({.warmup_steps = 10000,
                             .average_steps = 20000,
                             .min_average_steps = 10,
                             .sample_every = 100,
                             .sampled = "the profile",
                             .blocks = std::nullopt})});
  s.required_effects = {"fluid", "particles", "coupling", "point_loads"};
  s.measures = {
      {"viscosity_mPas", "mPa s",
       "sigma / (2 slope), slope of the bulk profile between the wall and forced layers, "
       "time-averaged"},
      {"shear_rate_s", "1/s", "that bulk slope"},
      {"viscosity_drift_rel", "",
       "viscosity of the averaging window's second half minus its first half's, over the "
       "viscosity: the window is past the start-up when near 0"},
      {"bulk_strain", "",
       "the bulk's shear strain over the whole run (shear rate times warmup and averaging time)"},
      {"relative_viscosity", "", "viscosity over the fluid's"},
      {"viscosity_uh_mPas", "mPa s",
       "sigma (h - t/4) / (2 u_mid), the paper's u / h with the fixed layers inside h"},
      {"shear_rate_uh_s", "1/s", "u_mid / h"},
      {"n_particles", "", "DPs in the channel"},
      {"n_fixed", "", "DPs held fixed at the walls"},
      {"n_forced", "", "DPs carrying the applied force"},
      {"coupling_gamma_pg_us", "nN s/m", "DP-fluid friction used"},
  };
  s.run = run;
  return s;
}

}  // namespace cytosol::harness
