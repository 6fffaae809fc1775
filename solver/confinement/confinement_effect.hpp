#pragma once
// The "confinement" effect: F*_soft (node_repulsion.hpp) between the DPs of
// world.points[dp_set] and the membrane nodes of the cells of world.points[cell_set], cell c
// on nodes [c n, (c + 1) n) as MembraneEffect keeps them, all sharing one mesh's triangles.
//   inner: the DPs are the cells' contents, split evenly and in order (cell c holds DPs
//          [c m, (c + 1) m), m = DPs / cells, as seeding places them); each DP feels its own
//          cell's nodes only, and a leak is a DP outside its cell.
//   outer: a suspension around the cells; every DP feels every cell, a leak is a DP inside one.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solver/confinement/confinement_params.hpp"
#include "solver/confinement/node_dissipation.hpp"
#include "solver/confinement/node_grid.hpp"
#include "solver/confinement/node_repulsion.hpp"
#include "solver/mesh/mesh.hpp"
#include "solver/scene/effect.hpp"
#include "solver/scene/world.hpp"

namespace cytosol::confinement {

class ConfinementEffect final : public Effect {
 public:
  // `relaxed` is the cells' mesh at rest: its triangles serve every cell and its edges are
  // checked against c* (edge_rule.hpp). Throws std::invalid_argument when the rule fails,
  // for cells < 0, or when both sets are the same.
  ConfinementEffect(std::size_t dp_set, std::size_t cell_set, const Mesh& relaxed, int cells,
                    const ConfinementParams& params);

  static constexpr std::string_view kName = "confinement";
  std::string_view name() const override { return kName; }
  // Inner: in parallel over cells (their DPs and nodes are disjoint); outer: serial.
  void add_forces(World& world) override;
  // dt < 2 sqrt(m / (2 z k)) (Gershgorin, as for the DP pairs): k = -dF*/dd at the contact
  // distance 0.9 c*, z the most contacts within reach (c*, or the dissipation's cutoff when
  // larger) of any DP or node now (at least 1), m the lighter of a DP and a node; with the
  // dissipation also dt < m / (z gamma_dpd), the DP pairs' DPD bound. Throws std::invalid_argument
  // for a world it cannot act on.
  double dt_bound_us(const World& world) const override;
  // DP-node contacts closer than close_fraction c* in the last add_forces (count, minimum
  // distance), then leaks (count) with the cells' largest force-free hole now against c*
  // (edge_rule.hpp); empty when neither.
  std::string health(const World& world) const override;

  // Inner: DPs outside their own cell; outer: DPs inside any cell (inside_mesh.hpp).
  std::size_t leaks(const World& world) const;
  const Contacts& last_contacts() const { return contacts_; }
  const ConfinementParams& params() const { return params_; }
  int cells() const { return cells_; }

 private:
  struct Sets {
    const PointSet& dps;
    const PointSet& cells;
  };
  // Both sets, checked: they exist, cells x nodes, and for inner DPs a multiple of cells.
  Sets sets(const World& world) const;
  std::span<const Vec3> cell_nodes(const PointSet& cells, int cell) const;
  // The DPs cell c acts on: [first, first + count).
  std::pair<std::size_t, std::size_t> dp_range(int cell, std::size_t dps) const;

  std::size_t dp_set_;
  std::size_t cell_set_;
  std::vector<Triangle> triangles_;
  std::size_t nodes_;
  int cells_;
  ConfinementParams params_;
  particles::SoftSphere force_;
  particles::DpdDissipative dissipation_;
  std::vector<ContactList> near_;  // per cell: its DP-node pairs, listed anew as they move
  Contacts contacts_;
  double rest_hole_um_ = 0.0;  // the relaxed mesh's largest covering radius
};

}  // namespace cytosol::confinement
