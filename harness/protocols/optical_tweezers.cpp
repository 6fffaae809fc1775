// The optical-tweezers experiment of Section 6 on the 1002-node RBC: equal and
// opposite forces on the nodes nearest each end of the cell's long axis (x),
// held until the axial and transversal diameters stop changing (Section 6.1,
// Table A6); then, optionally, the release: the forces are removed and the
// ratio of Eq. (7) decays, read as t_c (Section 6.2, Figure 6). With the effects
// particles and confinement the cell is filled with DPs (its cytosol, Section 6).
#include <algorithm>
#include <cmath>

#include "harness/measure/relaxation_fit.hpp"
#include "harness/measure/steady_state.hpp"
#include "harness/protocols/registry.hpp"
#include "harness/protocols/tweezers_setup.hpp"
#include "harness/sampled_loop.hpp"
#include "harness/snapshot/snapshot_series.hpp"
#include "solver/confinement/accessible_volume.hpp"
#include "solver/confinement/edge_rule.hpp"
#include "solver/core/ball.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/particles/measures.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {
namespace {

struct Diameters {
  double axial, transversal;
};

Diameters diameters(const PointSet& nodes) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& x : nodes.x)
    for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], x[a]), hi[a] = std::max(hi[a], x[a]);
  return {hi[0] - lo[0], hi[1] - lo[1]};
}

// Eq. (7): 1 at the release, 0 once the cell is round again (lambda = 1).
double release_ratio(double lambda, double lambda_max) {
  const double l2 = lambda * lambda, m2 = lambda_max * lambda_max;
  return (l2 - 1) * (m2 + 1) / ((l2 + 1) * (m2 - 1));
}

// The DPs' volume over the volume their centres reach free of the inner repulsion, in the
// cell as its nodes are (accessible_volume.hpp): the room its shape leaves them.
double phi_accessible(const Params& p, std::span<const Vec3> nodes, const TweezersScene& tw,
                      std::size_t n_dps) {
  const double r_h = p.num("r_h_um");
  const double v = confinement::accessible_volume_um3(nodes, tw.mesh.triangles,
                                                      tw.dps->confinement->params().c_star_um,
                                                      confinement::accessible_grid_um(r_h));
  return static_cast<double>(n_dps) * ball_volume(r_h) / v;
}

// The stretch until d_a is steady (Section 6.1, Table A6) and what it leaves: the series, the
// diameters, the cell's volume and area and, with DPs, their state in the stretched cell.
json stretch_to_equilibrium(Scene& scene, const TweezersScene& tw, const Params& p,
                            Progress& progress) {
  const PointSet& nodes = scene.world.points[tw.cell.set];
  std::vector<double> t_us, d_a, d_t;
  auto probe = [&] {
    const Diameters d = diameters(nodes);
    t_us.push_back(scene.world.time_us());
    d_a.push_back(d.axial);
    d_t.push_back(d.transversal);
    return d.axial;
  };
  auto series = [&] { return json{{"t_us", t_us}, {"d_a_um", d_a}, {"d_t_um", d_t}}; };
  auto load_series = [&](const json& j) {
    j.at("t_us").get_to(t_us), j.at("d_a_um").get_to(d_a), j.at("d_t_um").get_to(d_t);
  };
  const auto ss = run_to_steady(scene, probe, steady_criterion(p), progress,
                                SteadyCheckpoint("stretch", series, load_series));
  progress.snapshots().moment(scene, "stretched");
  const Diameters d = diameters(nodes);
  // DPs pressing on the membrane show as a volume above the rest volume (the volume
  // modulus balances their pressure) at nearly the rest area.
  const AreaVolume av = area_and_volume(nodes.x, tw.mesh.triangles);
  json stretch = {{"series", series()},
                  {"steps", ss.steps},
                  {"converged", ss.converged},
                  {"change_rel", ss.change_rel},
                  {"halfway_rel", ss.halfway_rel},
                  {"d_a_um", d.axial},
                  {"d_t_um", d.transversal},
                  {"volume_rel", av.volume_um3 / tw.cell.volume_um3},
                  {"area_rel", av.area_um2 / tw.cell.area_um2}};
  if (tw.dps) {
    const auto& dps = scene.world.points[tw.dps->set].x;
    stretch["leaks"] = tw.dps->confinement->leaks(scene.world);
    // Table 3's measure of a jammed cytosol, in the stretched cell.
    stretch["pairs"] = particles::measure_overlap(scene.world.domain, dps, p.num("r_h_um")).n_pairs;
    // The edge rule is checked at rest; the load and the DPs' pressure open the triangles.
    stretch["hole_um"] = confinement::largest_hole(nodes.x, tw.mesh.triangles).radius_um;
    stretch["phi_accessible"] = phi_accessible(p, nodes.x, tw, dps.size());
  }
  return stretch;
}

// What the release carries from one sample to the next. The stretch's outcome rides along, so
// that a run resumed in the release does not stretch again.
struct Release {
  json stretch;
  double t0_us = 0;
  std::vector<double> t_s{0.0}, ratio{1.0};
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(Release, stretch, t0_us, t_s, ratio)
};

// The release (Section 6.2, Figure 6): the loads off, Eq. (7) sampled for release_us and read
// as t_c. `stretch` comes back from a checkpoint of the release.
void release(Scene& scene, const TweezersScene& tw, const Params& p, Progress& progress,
             json& stretch, PointOutcome& out) {
  const PointSet& nodes = scene.world.points[tw.cell.set];
  tw.loads->clear();
  const auto every = p.integer("release_sample_every");
  const auto n =
      static_cast<std::int64_t>(std::ceil(p.num("release_us") / scene.world.dt_us / every));
  Release r{.stretch = stretch, .t0_us = scene.world.time_us()};
  SampledLoop loop(scene, progress, "release", r);
  stretch = r.stretch;
  const double lambda_max = stretch.at("d_a_um").get<double>() / stretch.at("d_t_um").get<double>();
  if (!(lambda_max > 1.0)) throw BadInput("the release needs a stretched cell (force_nN > 0)");
  loop.run(n, every, [&](std::int64_t) {
    const Diameters d = diameters(nodes);
    r.t_s.push_back((scene.world.time_us() - r.t0_us) * 1e-6);
    r.ratio.push_back(release_ratio(d.axial / d.transversal, lambda_max));
    // Eq. (7) at 1/e: the state t_c describes.
    if (r.ratio.back() < std::exp(-1.0) && r.ratio[r.ratio.size() - 2] >= std::exp(-1.0))
      progress.snapshots().moment(scene, "released_1e");
  });
  const RelaxationTimes tc = fit_relaxation(r.t_s, r.ratio, p.num("fit_window_us") * 1e-6);
  out.measured["t_c_s"] = tc.t_c;
  out.measured["t_c_free_s"] = tc.t_c_free;
  out.measured["t_c_amplitude"] = tc.amplitude;
  out.measured["t_1e_s"] = tc.t_1e;
  out.measured["lambda_max"] = lambda_max;
  out.measured["ratio_end"] = r.ratio.back();
  out.series["t_s"] = r.t_s;
  out.series["ratio"] = r.ratio;
  if (tw.dps) out.measured["leaks_released"] = double(tw.dps->confinement->leaks(scene.world));
}

// The stretch's measures, and with DPs theirs.
void measure_stretch(const json& stretch, const Scene& scene, const TweezersScene& tw,
                     const Params& p, PointOutcome& out) {
  for (const char* k : {"d_a_um", "d_t_um", "volume_rel", "area_rel"})
    out.measured[k] = stretch.at(k);
  out.measured["stretch_converged"] = stretch.at("converged").get<bool>() ? 1.0 : 0.0;
  out.measured["stretch_change_rel"] = stretch.at("change_rel");
  out.measured["stretch_halfway_rel"] = stretch.at("halfway_rel");
  out.measured["stretch_ms"] = 1e-3 * scene.world.dt_us * stretch.at("steps").get<double>();
  out.measured["coupling_gamma_pg_us"] = tw.cell.gamma;
  out.measured["coupling_gamma_rule_pg_us"] = tw.cell.gamma_rule;
  for (const auto& [name, values] : stretch.at("series").items()) out.series[name] = values;
  if (!tw.dps) return;
  const std::size_t n_dps = scene.world.points[tw.dps->set].size();
  out.measured["n_dps"] = double(n_dps);
  out.measured["seed_d_min_um"] = tw.dps->seed.d_min_um;
  out.measured["seed_pairs"] = double(tw.dps->seed.n_pairs);
  out.measured["pairs_stretched"] = stretch.at("pairs");
  out.measured["phi_accessible_rest"] = phi_accessible(p, tw.mesh.nodes, tw, n_dps);
  out.measured["phi_accessible_stretched"] = stretch.at("phi_accessible");
  out.measured["dp_coupling_gamma_pg_us"] = tw.dps->gamma;
  out.measured["leaks_stretched"] = stretch.at("leaks");
  out.measured["hole_stretched_um"] = stretch.at("hole_um");
  out.measured["hole_stretched_over_c_star"] =
      stretch.at("hole_um").get<double>() / tw.dps->confinement->params().c_star_um;
}

PointOutcome run(const Params& p, Progress& progress) {
  Scene scene;
  const TweezersScene tw = add_tweezers_scene(scene, p);
  const auto loaded_per_end = tw.loads->groups()[0].points.size();  // the release clears them
  progress.snapshots().watch(scene, tw.fluid_setup.units);
  progress.snapshots().moment(scene, "rest");
  json stretch;  // from the release's checkpoint when the run resumes there
  if (progress.checkpoint().pending_stage() != "release")
    stretch = stretch_to_equilibrium(scene, tw, p, progress);
  PointOutcome out;
  if (p.num("release_us") > 0) release(scene, tw, p, progress, stretch, out);
  measure_stretch(stretch, scene, tw, p, out);
  out.measured["loaded_nodes_per_end"] = double(loaded_per_end);
  out.cost.add(scene);
  return out;
}

}  // namespace

ProtocolSpec optical_tweezers_protocol() {
  ProtocolSpec s;
  s.name = "optical_tweezers";
  s.doc =
      "Optical tweezers on the RBC (Section 6): equal and opposite forces on the nodes nearest "
      "each end of x until the diameters are steady (Table A6), then optionally the release "
      "and the decay of Eq. (7), read as t_c (Figure 6).";
  s.parameters =
      concat({fluid_parameters(), rbc_parameters(), membrane_parameters(paper_rbc_params(), "RBC"),
              cytosol_parameters(), tweezers_parameters(), stretch_release_parameters()});
  s.required_effects = {"fluid", "membrane", "coupling", "point_loads"};
  s.optional_effects = {"particles", "confinement"};
  s.measures = {
      {"d_a_um", "um", "axial diameter (extent along x) at equilibrium"},
      {"d_t_um", "um", "transversal diameter (extent along y) at equilibrium"},
      {"volume_rel", "", "enclosed volume over the rest volume at the end of the stretch"},
      {"area_rel", "", "surface area over the rest area at the end of the stretch"},
      {"stretch_converged", "", "1 when the diameters met the steady criterion"},
      {"stretch_change_rel", "", "relative change of d_a over the last probe"},
      {"stretch_halfway_rel", "", "relative change of d_a since half the stretch"},
      {"stretch_ms", "ms", "time under the load until the stretch stopped"},
      {"coupling_gamma_pg_us", "nN s/m", "IB-DC friction per node"},
      {"coupling_gamma_rule_pg_us", "nN s/m",
       "IB-DC friction per node the group's rule gives this mesh "
       "(solver/coupling/friction_rules.hpp)"},
      {"loaded_nodes_per_end", "", "nodes sharing each end's force"},
      {"n_dps", "", "DPs in the cell", "with DPs"},
      {"seed_d_min_um", "um", "closest DP pair of the relaxed seeding", "with DPs"},
      {"seed_pairs", "", "DP pairs closer than 2 r_h in the relaxed seeding (Table 3's n_pairs)",
       "with DPs"},
      {"pairs_stretched", "", "DP pairs closer than 2 r_h at the end of the stretch", "with DPs"},
      {"phi_accessible_rest", "",
       "the DPs' volume over the relaxed cell's volume their centres reach farther than c* "
       "from every node (phi_overlap's phi_accessible)",
       "with DPs"},
      {"phi_accessible_stretched", "", "the same in the cell at the end of the stretch",
       "with DPs"},
      {"dp_coupling_gamma_pg_us", "nN s/m", "DP-fluid friction", "with DPs"},
      {"leaks_stretched", "", "DPs outside the cell at the end of the stretch", "with DPs"},
      {"leaks_released", "", "DPs outside the cell at the end of the release",
       "with DPs and release_us > 0"},
      {"hole_stretched_um", "um",
       "the stretched membrane's largest covering radius (edge rule's force-free hole)",
       "with DPs"},
      {"hole_stretched_over_c_star", "", "that hole over c*: at 1 a DP can slip through unrepelled",
       "with DPs"},
      {"t_c_s", "s", "fit of exp(-t / t_c) over the window", "release_us > 0"},
      {"t_c_free_s", "s", "fit of A exp(-t / t_c) over the window", "release_us > 0"},
      {"t_c_amplitude", "", "that A", "release_us > 0"},
      {"t_1e_s", "s", "first time Eq. (7) falls below 1/e", "release_us > 0"},
      {"lambda_max", "", "d_a / d_t just before the release", "release_us > 0"},
      {"ratio_end", "", "Eq. (7) at the end of the release", "release_us > 0"},
  };
  s.run = run;
  s.snapshots = true;
  return s;
}

}  // namespace cytosol::harness
