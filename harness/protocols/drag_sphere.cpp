// The falling-sphere viscometer of Section 5.2.2 (Table 2, Figure 4): a
// membrane sphere dragged by a constant force through a fluid at rest in a
// closed cube with no-slip walls; terminal velocity against Stokes' v_inf.
#include <algorithm>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "harness/measure/boundary_correction.hpp"
#include "harness/protocols/drag_setup.hpp"
#include "harness/protocols/registry.hpp"

namespace cytosol::harness {
namespace {

PointOutcome run(const Params& p, Progress& progress) {
  const double L = p.num("box_um"), R = p.num("sphere_radius_um");
  const EmptyBoxDrag d = drag_in_empty_box(p, progress);
  const double ratio = d.v_term_um_us / d.v_inf_um_us;
  PointOutcome out;
  out.cost = d.cost;
  out.measured["terminal_velocity_mm_s"] = d.v_term_um_us * 1e3;
  out.measured["v_inf_mm_s"] = d.v_inf_um_us * 1e3;
  out.measured["boundary_effect_pct"] = 100.0 * (ratio - 1.0);
  out.measured["R_over_L"] = R / L;
  out.measured["velocity_ratio"] = ratio;
  // This point's own fit of the series (a alone); the result's summary fits a and b over the sweep.
  out.measured["correction_a"] = fit_boundary_correction({R / L}, {ratio}).a;
  out.measured["coupling_gamma_pg_us"] = d.sphere.gamma;
  out.measured["coupling_gamma_rule_pg_us"] = d.sphere.gamma_rule;
  const double slip = d.v_term_um_us - d.u_term_um_us;
  out.measured["slip_mm_s"] = slip * 1e3;
  out.measured["coupling_force_share"] = coupling_force_share(d.sphere, slip, p.num("force_nN"));
  out.measured["mean_edge_um"] = d.sphere.mean_edge_um;
  out.measured["displacement_um"] = d.displacement_um;
  out.measured["reynolds"] =
      p.num("density_pg_um3") * d.v_term_um_us * 2 * R / p.num("viscosity_mPas");
  out.measured["converged"] = d.steady.converged ? 1.0 : 0.0;
  out.measured["steady_change_rel"] = d.steady.change_rel;
  out.series = {{"t_us", d.t_us}, {"v_mm_s", d.v_mm_s}};
  return out;
}

// The fits of one set of points: Figure 4's correction, and with two or more R/L the first
// reflection with the discrete sphere's own radius.
json fits(const std::vector<double>& x, const std::vector<double>& ratio) {
  const BoundaryCorrection c = fit_boundary_correction(x, ratio);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  json out = {{"boundary_correction",
               {{"form", "v / v_inf = 1 - a R/L + b (R/L)^3"},
                {"a", c.a},
                {"b", c.b},
                {"points", c.points},
                {"R_over_L_min", *lo},
                {"R_over_L_max", *hi}}}};
  if (*lo < *hi) {
    const FirstReflection f = fit_first_reflection(x, ratio);
    out["first_reflection"] = {{"form", "v / v_inf = s (1 - a R/L), s = R / R_h"},
                               {"s", f.s},
                               {"a", f.a},
                               {"points", f.points}};
  }
  return out;
}

// Figure 4's correction, fitted over the points of one resolution (grid_um, dt_us) and one
// IB-DC friction, all radii (the paper says the effect depends on R / L alone), for the report
// and for users correcting their own drag measurements. A sweep of several resolutions (the
// full tier's coarse-grid and large-step points, the accuracy against cost) or frictions is
// fitted per set in "by_resolution"; the top-level fits are the finest grid's, at its smallest
// time step and the first friction (the rule's, where it ran), so that neither the cheap points
// nor another friction enter Figure 4's line. "by_radius" fits the first reflection of each radius
// alone (at that resolution, where the radius has two or more R/L): the paper's claim holds
// where s = R / R_h is 1 for every radius and a is one number.
json summarize(const json& points) {
  auto knob = [](const json& p, const char* k) {
    const json& a = p.at("parameters");
    return a.contains(k) && a.at(k).is_number() ? a.at(k).get<double>() : 0.0;
  };
  // The rule's points share one set (their friction per node differs with the radius); a fixed
  // friction is its own.
  auto friction = [&](const json& p) {
    return p.at("parameters").value("coupling_rule", "") == "fixed" ? knob(p, "coupling_pg_us")
                                                                    : 0.0;
  };
  struct Series {
    std::vector<double> x, ratio;
  };
  // (grid_um, dt_us, friction) -> every radius together, and each radius alone
  std::map<std::tuple<double, double, double>, std::pair<Series, std::map<double, Series>>> by;
  std::set<double> frictions;
  for (const auto& p : points) {
    frictions.insert(friction(p));
    auto& [all, radii] = by[{knob(p, "grid_um"), knob(p, "dt_us"), friction(p)}];
    const double x = p.at("measured").at("R_over_L").get<double>();
    const double ratio = p.at("measured").at("velocity_ratio").get<double>();
    for (Series* s : {&all, &radii[knob(p, "sphere_radius_um")]}) {
      s->x.push_back(x);
      s->ratio.push_back(ratio);
    }
  }
  if (by.empty()) return json();
  const auto& [finest, reference] = *by.begin();
  json out = fits(reference.first.x, reference.first.ratio);
  json by_radius = json::array();
  for (const auto& [R, s] : reference.second) {
    if (R <= 0.0 || std::set<double>(s.x.begin(), s.x.end()).size() < 2) continue;
    const FirstReflection f = fit_first_reflection(s.x, s.ratio);
    by_radius.push_back({{"sphere_radius_um", R},
                         {"s", f.s},
                         {"a", f.a},
                         {"R_h_um", R / f.s},
                         {"points", f.points}});
  }
  if (by_radius.size() > 1) out["by_radius"] = by_radius;
  // Named only where the result holds several, so that one friction's sets read as before.
  auto set_keys = [&](json& r, const std::tuple<double, double, double>& key) {
    r["grid_um"] = std::get<0>(key);
    r["dt_us"] = std::get<1>(key);
    if (frictions.size() < 2) return;
    r["coupling_rule"] = std::get<2>(key) > 0.0 ? "fixed" : "busik2018";
    if (std::get<2>(key) > 0.0) r["coupling_pg_us"] = std::get<2>(key);
  };
  if (by.size() > 1) {
    out["resolution"] = json::object();
    set_keys(out["resolution"], finest);
    out["by_resolution"] = json::array();
    for (const auto& [key, series] : by) {
      json r = fits(series.first.x, series.first.ratio);
      set_keys(r, key);
      out["by_resolution"].push_back(r);
    }
  }
  return out;
}

}  // namespace

ProtocolSpec drag_sphere_protocol() {
  ProtocolSpec s;
  s.name = "drag_sphere";
  s.doc =
      "Falling-sphere viscometer (Section 5.2.2, Table 2, Figure 4): a membrane sphere dragged "
      "by a force through fluid at rest in a closed cube; terminal velocity against Stokes.";
  s.parameters = concat(
      {drag_in_empty_box_parameters(),
       {text("group", "",
             "a label that selects points in checks and figures (e.g. two radii at one R/L); no "
             "physics")}});
  s.required_effects = {"fluid", "membrane", "coupling", "point_loads"};
  s.measures = {
      {"terminal_velocity_mm_s", "mm/s", "mean node velocity along the force at the end"},
      {"v_inf_mm_s", "mm/s", "Stokes: F / (6 pi eta R)"},
      {"boundary_effect_pct", "%", "100 (v_term - v_inf) / v_inf (Eq. 6)"},
      {"R_over_L", "", "sphere radius over box side"},
      {"velocity_ratio", "", "v_term / v_inf, the boundary correction at this R/L"},
      {"correction_a", "",
       "a of v/v_inf = 1 - a R/L fitted to this point alone "
       "(harness/measure/boundary_correction.hpp)"},
      {"coupling_gamma_pg_us", "nN s/m", "IB-DC friction per node used"},
      {"coupling_gamma_rule_pg_us", "nN s/m",
       "IB-DC friction per node the group's rule gives this mesh "
       "(solver/coupling/friction_rules.hpp)"},
      {"slip_mm_s", "mm/s",
       "the nodes' velocity minus the fluid's at the nodes, at the end: F / (N gamma) when "
       "terminal, part of v_term (harness/measure/fluid_at_points.hpp)"},
      {"coupling_force_share", "", "N gamma slip / F: 1 when terminal"},
      {"mean_edge_um", "um", "mean edge of the sphere mesh"},
      {"displacement_um", "um", "distance the sphere travelled"},
      {"reynolds", "", "rho v 2R / eta"},
      {"converged", "", "1 when the terminal-velocity criterion was met"},
      {"steady_change_rel", "", "relative change of v over the last probe interval"},
  };
  s.run = run;
  s.summarize = summarize;
  return s;
}

}  // namespace cytosol::harness
