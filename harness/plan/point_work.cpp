#include "harness/plan/point_work.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "harness/schema.hpp"

namespace cytosol::harness {
namespace {

constexpr double kPi = std::numbers::pi;

double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// DPs at volume fraction phi in `volume_um3`, as the seedings count them.
double dps(const Params& p, double volume_um3) {
  return std::round(p.num("phi") * volume_um3 / sphere_volume(p.num("r_h_um")));
}

double cube_nodes(double side_um, double grid_um) {
  return std::pow(std::round(side_um / grid_um), 3);
}

// The RBC's rest volume: 93.3 um^3 at the Evans-Fung diameter 7.82 um (1392 DPs at phi 0.5 and
// 1300 at 0.467, r_h 0.2 um, as the tweezers and phi_overlap seed them), scaled with the
// diameter cubed.
double rbc_volume_um3(double diameter_um) { return 93.3 * std::pow(diameter_um / 7.82, 3); }

Stage fixed(double nodes, double membrane, double particles, double steps) {
  return {nodes, membrane, particles, steps, steps};
}

// The steady-state stages stop between min_steps (or one probe) and max_steps.
Stage until_steady(double nodes, double membrane, double particles, const Params& p) {
  const double first = p.values().contains("min_steps") ? p.num("min_steps") : p.num("check_every");
  return {nodes, membrane, particles, std::max(first, p.num("check_every")), p.num("max_steps")};
}

PointWork mirrored_couette(const Params& p) {
  const double g = p.num("grid_um");
  const double nodes =
      std::round(p.num("channel_height_um") / g) * std::pow(std::round(p.num("width_um") / g), 2);
  return {{until_steady(nodes, 0, 0, p)}};
}

PointWork phi_overlap(const Params& p) {
  PointWork w;
  w.in_cell = p.str("boundaries") == "rbc";
  w.relaxed_particles = dps(p, w.in_cell ? rbc_volume_um3(7.82) : std::pow(p.num("box_um"), 3));
  w.seedings = p.num("replications");
  return w;
}

PointWork parallel_plates(const Params& p) {
  const double g = p.num("grid_um"), w = p.num("width_um"), h = p.num("channel_height_um");
  const double nodes = std::round(h / g) * std::pow(std::round(w / g), 2);
  return {{fixed(nodes, 0, dps(p, h * w * w), p.num("warmup_steps") + p.num("average_steps"))}};
}

PointWork drag_sphere(const Params& p) {
  return {
      {until_steady(cube_nodes(p.num("box_um"), p.num("grid_um")), p.num("sphere_nodes"), 0, p)}};
}

// The empty box to the terminal velocity, then the suspension's warm-up and averaging.
PointWork drag_in_suspension(const Params& p) {
  const double nodes = cube_nodes(p.num("box_um"), p.num("grid_um")), n = p.num("sphere_nodes");
  const double outside = std::pow(p.num("box_um"), 3) - sphere_volume(p.num("sphere_radius_um"));
  return {{until_steady(nodes, n, 0, p),
           fixed(nodes, n, dps(p, outside), p.num("warmup_steps") + p.num("average_steps"))}};
}

// The stretch until steady, then the release sampled every release_sample_every steps.
PointWork optical_tweezers(const Params& p) {
  const double g = p.num("grid_um");
  const double nodes = std::round(p.num("box_x_um") / g) * std::round(p.num("box_y_um") / g) *
                       std::round(p.num("box_z_um") / g);
  const double n = p.num("rbc_nodes"),
               in_cell = p.num("phi") > 0 ? dps(p, rbc_volume_um3(p.num("rbc_diameter_um"))) : 0;
  const double every = p.num("release_sample_every");
  const double release = std::ceil(p.num("release_us") / p.num("dt_us") / every) * every;
  return {{until_steady(nodes, n, in_cell, p), fixed(nodes, n, in_cell, release)}};
}

PointWork conservation_drift(const Params& p) {
  return {{fixed(cube_nodes(p.num("box_um"), p.num("grid_um")), p.num("sphere_nodes"), 0,
                 p.num("steps"))}};
}

}  // namespace

PointWork point_work(const std::string& protocol, const Params& p) {
  static const std::map<std::string, std::function<PointWork(const Params&)>> models = {
      {"mirrored_couette", mirrored_couette},     {"phi_overlap", phi_overlap},
      {"parallel_plates", parallel_plates},       {"drag_sphere", drag_sphere},
      {"drag_in_suspension", drag_in_suspension}, {"optical_tweezers", optical_tweezers},
      {"conservation_drift", conservation_drift},
  };
  const auto m = models.find(protocol);
  if (m == models.end())
    throw CaseError("plan: protocol " + protocol +
                    " has no cost model in harness/plan/point_work.cpp");
  PointWork w = m->second(p);
  for (const auto& s : w.stages) w.fluid_nodes_max = std::max(w.fluid_nodes_max, s.fluid_nodes);
  w.f32 = p.values().value("precision", "f64") == "f32";
  return w;
}

}  // namespace cytosol::harness
