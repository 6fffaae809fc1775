#include "solver/confinement/node_grid.hpp"

#include <algorithm>
#include <stdexcept>

#include "solver/confinement/bins.hpp"

namespace cytosol::confinement {

void NodeGrid::build(std::span<const Vec3> nodes, double cutoff_um) {
  if (!(cutoff_um > 0.0)) throw std::invalid_argument("NodeGrid: cutoff_um must be > 0");
  box_ = nonempty_node_box(nodes);
  const Vec3 extent = box_.sizes().cwiseMax(cutoff_um);
  const double max_cells = 2.0 * static_cast<double>(nodes.size()) + 27.0;
  const double cell_um = std::max(cutoff_um, std::cbrt(extent.prod() / max_cells));
  inv_cell_ = 1.0 / cell_um;
  for (int k = 0; k < 3; ++k)
    n_[k] = std::max(1, static_cast<int>(std::ceil(box_.sizes()[k] * inv_cell_ + 1e-12)));

  // Counting sort by cell, stable in the node index. The top face belongs to the last cell.
  std::vector<std::uint32_t> cell_of(nodes.size());
  start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    std::size_t c = 0;
    for (int k = 2; k >= 0; --k) {
      c = c * n_[k] + bin_index(nodes[i][k], box_.min()[k], inv_cell_, n_[k]);
    }
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++start_[c + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  order_.resize(nodes.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::uint32_t i = 0; i < nodes.size(); ++i) order_[fill[cell_of[i]]++] = i;
}

}  // namespace cytosol::confinement
