#pragma once
// The `membrane` effect: N cells of one type, sharing one MembraneModel, stored
// contiguously in world.points[set_index] (cell c on nodes [c n, (c + 1) n)).
// Build the point set with make_cell_points (cell_points.hpp). Positions are
// unwrapped: the integrator never folds them, so a cell is never cut by a
// periodic boundary (fold only for lattice look-ups).
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "solver/membrane/membrane_model.hpp"
#include "solver/scene/effect.hpp"
#include "solver/scene/world.hpp"

namespace cytosol {

class MembraneEffect final : public Effect {
 public:
  MembraneEffect(MembraneModel model, std::size_t set_index, int cells);

  static constexpr std::string_view kName = "membrane";
  std::string_view name() const override { return kName; }
  // All cells, in parallel over cells (OpenMP).
  void add_forces(World& world) override;
  // min(2 sqrt(m / k), 2 m / c) with the set's point mass m and the model's
  // stiffness and damping bounds (stiffness_bound.hpp).
  double dt_bound_us(const World& world) const override;
  // The first of: a non-finite position, an edge stretched beyond strain_limit
  // (lambda = L / r0 > limit or < 1 / limit), an inverted triangle; naming the
  // quantity, its value and the cell.
  std::string health(const World& world) const override;

  const MembraneModel& model() const { return model_; }
  int cells() const { return cells_; }
  std::size_t set_index() const { return set_index_; }
  // Throws std::out_of_range for a cell outside [0, cells()).
  std::span<const Vec3> cell_positions(const World& world, int cell) const;

  double strain_limit = 3.0;

 private:
  std::string where(const World& world, int cell, int edge) const;
  // The effect's point set; throws std::invalid_argument if it is missing or
  // not cells * nodes long.
  const PointSet& points(const World& world) const;

  MembraneModel model_;
  std::size_t set_index_;
  int cells_;
};

}  // namespace cytosol
