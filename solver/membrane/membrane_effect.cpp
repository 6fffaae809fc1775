#include "solver/membrane/membrane_effect.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace cytosol {

MembraneEffect::MembraneEffect(MembraneModel model, std::size_t set_index, int cells)
    : model_(std::move(model)), set_index_(set_index), cells_(cells) {
  if (cells < 0) throw std::invalid_argument("membrane: cells must be >= 0");
}

const PointSet& MembraneEffect::points(const World& world) const {
  if (set_index_ >= world.points.size())
    throw std::invalid_argument("membrane: no point set " + std::to_string(set_index_));
  const PointSet& set = world.points[set_index_];
  const std::size_t expected = static_cast<std::size_t>(cells_) * model_.nodes();
  if (set.size() != expected || set.v.size() != expected || set.f.size() != expected)
    throw std::invalid_argument("membrane: point set '" + set.name + "' has " +
                                std::to_string(set.size()) + " points, expected " +
                                std::to_string(cells_) + " cells x " +
                                std::to_string(model_.nodes()) + " nodes");
  return set;
}

std::span<const Vec3> MembraneEffect::cell_positions(const World& world, int cell) const {
  if (cell < 0 || cell >= cells_)
    throw std::out_of_range("membrane: no cell " + std::to_string(cell) + " of " +
                            std::to_string(cells_));
  const std::size_t n = model_.nodes();
  return std::span<const Vec3>(points(world).x).subspan(cell * n, n);
}

void MembraneEffect::add_forces(World& world) {
  points(world);  // throws unless the set holds cells x nodes points
  PointSet& set = world.points[set_index_];
  const std::size_t n = model_.nodes();
  const std::span<const Vec3> x(set.x), v(set.v);
  const std::span<Vec3> f(set.f);
  // One cell is one task: no parallel region for it (its start-up would cost
  // more than the cell).
#pragma omp parallel for schedule(static) if (cells_ > 1)
  for (int c = 0; c < cells_; ++c)
    model_.add_forces(x.subspan(c * n, n), v.subspan(c * n, n), f.subspan(c * n, n));
}

double MembraneEffect::dt_bound_us(const World& world) const {
  return explicit_dt_bound_us(model_.stiffness(), points(world).mass_pg);
}

// Where an edge lies, for a reader telling a cell's tip from its rim: its midpoint from the
// centre of the cell's nodes, in um.
std::string MembraneEffect::where(const World& world, int cell, int edge) const {
  const std::span<const Vec3> x = cell_positions(world, cell);
  const EdgeWings& e = model_.reference().edges.at(static_cast<std::size_t>(edge));
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : x) centre += p;
  centre /= static_cast<double>(x.size());
  const Vec3 mid = 0.5 * (x[e.b] + x[e.c]) - centre;
  std::ostringstream at;
  at << ", midpoint (" << mid.x() << ", " << mid.y() << ", " << mid.z()
     << ") um from the cell's centre";
  return at.str();
}

std::string MembraneEffect::health(const World& world) const {
  for (int c = 0; c < cells_; ++c) {
    const MembraneDiagnostics d = model_.diagnostics(cell_positions(world, c));
    std::ostringstream why;
    if (d.first_non_finite_node >= 0)
      why << "non-finite position of node " << d.first_non_finite_node << " in cell " << c;
    else if (d.max_edge_ratio > strain_limit)
      why << "edge stretch ratio lambda = " << d.max_edge_ratio << " above " << strain_limit
          << " (edge " << d.max_ratio_edge << where(world, c, d.max_ratio_edge) << ") in cell "
          << c;
    else if (d.min_edge_ratio < 1.0 / strain_limit)
      why << "edge stretch ratio lambda = " << d.min_edge_ratio << " below 1/" << strain_limit
          << " (edge " << d.min_ratio_edge << ") in cell " << c;
    else if (d.inverted_triangles > 0)
      why << "inverted triangles = " << d.inverted_triangles << " in cell " << c;
    if (!why.str().empty()) return why.str();
  }
  return {};
}

}  // namespace cytosol
