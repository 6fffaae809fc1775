#include "solver/confinement/confinement_effect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "solver/confinement/bins.hpp"
#include "solver/confinement/edge_rule.hpp"
#include "solver/confinement/inside_mesh.hpp"
#include "solver/particles/conservative.hpp"

namespace cytosol::confinement {

ConfinementEffect::ConfinementEffect(std::size_t dp_set, std::size_t cell_set, const Mesh& relaxed,
                                     int cells, const ConfinementParams& params)
    : dp_set_(dp_set),
      cell_set_(cell_set),
      triangles_(relaxed.triangles),
      nodes_(relaxed.nodes.size()),
      cells_(cells),
      params_(params),
      force_(params.force()),
      dissipation_(params.dissipation()) {
  if (cells < 0) throw std::invalid_argument("confinement: cells must be >= 0");
  if (dp_set == cell_set)
    throw std::invalid_argument("confinement: the DPs and the cells need two point sets");
  if (!(params.close_fraction >= 0.0))
    throw std::invalid_argument("confinement: close_fraction must be >= 0");
  rest_hole_um_ = require_edge_rule(relaxed, params.c_star_um).max_gap_um;
}

ConfinementEffect::Sets ConfinementEffect::sets(const World& world) const {
  for (std::size_t s : {dp_set_, cell_set_})
    if (s >= world.points.size())
      throw std::invalid_argument("confinement: no point set " + std::to_string(s) +
                                  " (the world has " + std::to_string(world.points.size()) + ")");
  const Sets out{world.points[dp_set_], world.points[cell_set_]};
  std::ostringstream msg;
  if (out.cells.size() != cells_ * nodes_)
    msg << "point set '" << out.cells.name << "' has " << out.cells.size() << " points, expected "
        << cells_ << " cells x " << nodes_ << " nodes";
  else if (params_.side == Side::inner && cells_ > 0 && out.dps.size() % cells_ != 0)
    msg << "inner DPs: " << out.dps.size() << " in '" << out.dps.name
        << "' do not split evenly into " << cells_ << " cells";
  if (!msg.str().empty()) throw std::invalid_argument("confinement: " + msg.str());
  return out;
}

std::span<const Vec3> ConfinementEffect::cell_nodes(const PointSet& cells, int cell) const {
  return std::span<const Vec3>(cells.x).subspan(cell * nodes_, nodes_);
}

std::pair<std::size_t, std::size_t> ConfinementEffect::dp_range(int cell, std::size_t dps) const {
  if (params_.side == Side::outer) return {0, dps};
  const std::size_t per_cell = dps / cells_;
  return {cell * per_cell, per_cell};
}

void ConfinementEffect::add_forces(World& world) {
  (void)sets(world);
  PointSet& dps = world.points[dp_set_];
  PointSet& cells = world.points[cell_set_];
  near_.resize(cells_);
  std::vector<Contacts> per_cell(cells_);
  const double close_um = params_.close_fraction * params_.c_star_um;
#pragma omp parallel for schedule(static) if (params_.side == Side::inner && cells_ > 1)
  for (int c = 0; c < cells_; ++c) {
    const auto [first, count] = dp_range(c, dps.size());
    const std::span<const Vec3> nodes = cell_nodes(cells, c);
    const std::span<const Vec3> contents = std::span<const Vec3>(dps.x).subspan(first, count);
    near_[c].update(nodes, world.domain, contents, params_.reach_um());
    per_cell[c] =
        add_node_repulsion(force_, near_[c], nodes, world.domain, contents,
                           std::span<Vec3>(dps.f).subspan(first, count),
                           std::span<Vec3>(cells.f).subspan(c * nodes_, nodes_), close_um);
    if (dissipation_.active())
      add_node_dissipation(dissipation_, near_[c], nodes,
                           std::span<const Vec3>(cells.v).subspan(c * nodes_, nodes_), world.domain,
                           contents, std::span<const Vec3>(dps.v).subspan(first, count),
                           std::span<Vec3>(dps.f).subspan(first, count),
                           std::span<Vec3>(cells.f).subspan(c * nodes_, nodes_));
  }
  contacts_ = {};
  for (const Contacts& c : per_cell) contacts_.merge(c);
}

double ConfinementEffect::dt_bound_us(const World& world) const {
  const Sets s = sets(world);
  std::vector<std::size_t> per_dp(s.dps.size(), 0), per_node(s.cells.size(), 0);
  NodeGrid grid;
  for (int c = 0; c < cells_; ++c) {
    // Not a structured binding: the lambda below captures `first`, which clang 14 (the fuzz
    // build) cannot do for a binding.
    const std::pair<std::size_t, std::size_t> range = dp_range(c, s.dps.size());
    const std::size_t first = range.first, count = range.second;
    const std::span<const Vec3> nodes = cell_nodes(s.cells, c);
    grid.build(nodes, params_.reach_um());
    for_each_contact(grid, nodes, world.domain,
                     std::span<const Vec3>(s.dps.x).subspan(first, count), params_.reach_um(),
                     [&](std::size_t i, std::uint32_t j, const Vec3&, double) {
                       ++per_dp[first + i];
                       ++per_node[c * nodes_ + j];
                     });
  }
  std::size_t z = 1;
  for (const auto* counts : {&per_dp, &per_node})
    if (!counts->empty()) z = std::max(z, *std::max_element(counts->begin(), counts->end()));
  const double k = force_.stiffness_nN_per_um(particles::contact_distance_um(params_.c_star_um));
  const double m = std::min(s.dps.mass_pg, s.cells.mass_pg);
  double bound = k > 0.0 ? 2.0 * std::sqrt(m / (2.0 * static_cast<double>(z) * k))
                         : std::numeric_limits<double>::infinity();
  if (dissipation_.active())
    bound = std::min(bound, m / (static_cast<double>(z) * params_.gamma_dpd));
  return bound;
}

std::size_t ConfinementEffect::leaks(const World& world) const {
  const Sets s = sets(world);
  std::vector<std::uint8_t> inside(s.dps.size(), 0);  // outer: a DP inside any cell counts once
  std::size_t out = 0;
  for (int c = 0; c < cells_; ++c) {
    const auto [first, count] = dp_range(c, s.dps.size());
    const std::span<const Vec3> nodes = cell_nodes(s.cells, c);
    const InsideTest test(nodes, triangles_);
    const Vec3 centre = node_box(nodes).center();
    for (std::size_t i = first; i < first + count; ++i)
      inside[i] |= test.inside(nearest_image(world.domain, s.dps.x[i], centre)) ? 1 : 0;
    if (params_.side == Side::inner)
      out += count - static_cast<std::size_t>(
                         std::count(inside.begin() + first, inside.begin() + first + count, 1));
  }
  if (params_.side == Side::outer)
    out = static_cast<std::size_t>(std::count(inside.begin(), inside.end(), 1));
  return out;
}

std::string ConfinementEffect::health(const World& world) const {
  std::ostringstream msg;
  if (contacts_.close > 0)
    msg << contacts_.close << " DP-membrane contacts closer than " << params_.close_fraction
        << " c* = " << params_.close_fraction * params_.c_star_um << " um (min distance "
        << contacts_.d_min_um << " um)";
  if (const std::size_t n = leaks(world); n > 0) {
    msg << (msg.str().empty() ? "" : "; ") << n
        << (params_.side == Side::inner ? " DPs outside their cell" : " DPs inside a cell");
    // The edge rule holds at rest; a deformed membrane may have opened a hole past c*.
    const PointSet& cells = sets(world).cells;
    Hole widest;
    int in_cell = 0;
    for (int c = 0; c < cells_; ++c)
      if (const Hole h = largest_hole(cell_nodes(cells, c), triangles_);
          h.radius_um > widest.radius_um)
        widest = h, in_cell = c;
    msg << " (the membrane's largest force-free hole now " << widest.radius_um << " um, triangle "
        << widest.triangle << " of cell " << in_cell << ", against c* = " << params_.c_star_um
        << " um; " << rest_hole_um_ << " um at rest"
        << (widest.radius_um >= params_.c_star_um
                ? ": the deformed membrane has a hole c* no longer closes)"
                : ")");
  }
  return msg.str();
}

}  // namespace cytosol::confinement
