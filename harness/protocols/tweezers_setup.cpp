#include "harness/protocols/tweezers_setup.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "harness/measure/steady_state.hpp"

namespace cytosol::harness {
namespace {

// The `fraction` of nodes with the largest (sign +1) or smallest (-1) x.
std::vector<std::size_t> end_nodes(const PointSet& nodes, double fraction, int sign) {
  std::vector<std::size_t> idx(nodes.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  const auto n =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(fraction * nodes.size())));
  std::partial_sort(idx.begin(), idx.begin() + n, idx.end(), [&](std::size_t a, std::size_t b) {
    return sign * nodes.x[a].x() > sign * nodes.x[b].x();
  });
  idx.resize(n);
  return idx;
}

}  // namespace

std::vector<KeySpec> tweezers_parameters() {
  return {
      positive("box_x_um", "um", 32.0, "periodic box along the stretch", 1e4),
      positive("box_y_um", "um", 20.0, "periodic box, transversal", 1e4),
      positive("box_z_um", "um", 16.0, "periodic box along the cell's short axis", 1e4),
      number("force_nN", "nN", 0.192, "stretching force on each end", 0.0, 100.0),
      positive("end_fraction", "", 0.05,
               "fraction of the nodes, nearest each end, sharing the force", 0.5),
  };
}

std::vector<KeySpec> stretch_release_parameters() {
  return concat(
      {steady_parameters({.probe = "d_a",
                          .check_every = 2000,
                          .steady_tol = 1e-4,
                          .steady_halfway_tol = 0.02,
                          .min_steps = 20000,
                          .max_steps = 400000}),
       {number("release_us", "us", 0.0, "time followed after the release; 0: no release", 0.0, 1e8),
        integer("release_sample_every", 200, "steps between samples of Eq. (7)", 1, 1e7),
        positive("fit_window_us", "us", 10000.0,
                 "t_c is fitted over [0, fit_window] after the release", 1e9)}});
}

TweezersScene add_tweezers_scene(Scene& scene, const Params& p) {
  const Vec3 box(p.num("box_x_um"), p.num("box_y_um"), p.num("box_z_um"));
  TweezersScene t{.fluid_setup = fluid_setup(p, box, {false, false, false}),
                  .fluid = nullptr,
                  .mesh = rbc_mesh(p),
                  .cell = {},
                  .dps = std::nullopt,
                  .loads = nullptr,
                  .coupling = nullptr};
  set_box(scene, t.fluid_setup);
  t.fluid = &add_fluid(scene, t.fluid_setup);
  t.cell = add_cell(scene, p, t.mesh, 0.5 * box);
  if (p.num("phi") > 0) {
    if (!(p.has_effect("particles") && p.has_effect("confinement")))
      throw BadInput(
          "phi > 0 fills the cell with DPs: the case needs the effects particles and confinement");
    t.dps = add_cytosol(scene, p, t.mesh, t.cell, 0.5 * box);
  }
  const PointSet& nodes = scene.world.points[t.cell.set];  // the point sets are complete now
  const double F = p.num("force_nN"), fraction = p.num("end_fraction");
  t.loads = &scene.add(std::make_unique<PointLoads>());
  t.loads->add({t.cell.set, end_nodes(nodes, fraction, +1), Vec3(F, 0, 0)});
  t.loads->add({t.cell.set, end_nodes(nodes, fraction, -1), Vec3(-F, 0, 0)});
  t.coupling = &scene.add(std::make_unique<FrictionCoupling>(*t.fluid, t.fluid_setup.units));
  t.coupling->couple(t.cell.set, t.cell.gamma);
  if (t.dps) t.coupling->couple(t.dps->set, t.dps->gamma, t.dps->implicit);
  return t;
}

}  // namespace cytosol::harness
