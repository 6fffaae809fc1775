#pragma once
// The nodes of one cell binned in a cubic grid over their bounding box, to find the nodes
// within a cutoff of a DP in constant time. Cells are no narrower than the cutoff, so the
// 27 cells around a point hold every node within it; at most about 2 n + 27 cells (a flat
// or stretched cell gets wider ones). Positions are the cell's own (unwrapped) frame.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/core/vec.hpp"

namespace cytosol::confinement {

class NodeGrid {
 public:
  // Throws std::invalid_argument for cutoff_um <= 0.
  void build(std::span<const Vec3> nodes, double cutoff_um);

  const Eigen::AlignedBox3d& box() const { return box_; }
  // The rings of cells around a point that hold every node within radius_um of it.
  int rings(double radius_um) const {
    return std::max(1, static_cast<int>(std::ceil(radius_um * inv_cell_)));
  }
  // Calls f(j) for each node j in the cells up to `ring` cells around p (one ring: a
  // superset of the nodes within the cutoff), none when p lies more than `ring` cells
  // outside the box. Nodes in ascending order within a cell, cells in (z, y, x) order: the
  // same calls for the same input, and the nodes of the inner rings in the same order
  // whatever the ring.
  template <class F>
  void for_each_candidate(const Vec3& p, F&& f, int ring = 1) const {
    std::array<int, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k) {
      const double t = std::floor((p[k] - box_.min()[k]) * inv_cell_);
      if (!(t >= -ring && t <= n_[k] - 1 + ring)) return;  // also NaN
      lo[k] = std::max(0, static_cast<int>(t) - ring);
      hi[k] = std::min(n_[k] - 1, static_cast<int>(t) + ring);
    }
    for (int c = lo[2]; c <= hi[2]; ++c)
      for (int b = lo[1]; b <= hi[1]; ++b) {
        const std::size_t row = (static_cast<std::size_t>(c) * n_[1] + b) * n_[0];
        for (std::uint32_t s = start_[row + lo[0]]; s < start_[row + hi[0] + 1]; ++s) f(order_[s]);
      }
  }

 private:
  Eigen::AlignedBox3d box_;
  double inv_cell_ = 1.0;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::uint32_t> start_;  // CSR over cells (x fastest)
  std::vector<std::uint32_t> order_;  // node indices grouped by cell
};

}  // namespace cytosol::confinement
