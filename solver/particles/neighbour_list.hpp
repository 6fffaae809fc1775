#pragma once
// Linear-time neighbour search for DPs: a cell grid over a Domain and a Verlet half list.
//
// Points are binned into cells no smaller than the list radius (cutoff + skin), sorted by
// cell into "slots", and each slot i keeps the slots j > i closer than the list radius,
// under the minimum image on periodic axes (bounded axes never wrap). Every pair appears
// once. The list is reused until some point moved more than skin / 2 since it was built.
// The slots are split into chunks (a count that depends on N only, never on the thread
// count) so that the force sums in pair_sum.hpp run in parallel and give the same bits
// on any number of threads.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/core/domain.hpp"
#include "solver/core/vec.hpp"
#include "solver/particles/parallel.hpp"

namespace cytosol::particles {

// Minimum-image separation, branch free: bounded axes carry a zero inverse length.
class MinImage {
 public:
  explicit MinImage(const Domain& d);
  Vec3 operator()(const Vec3& a, const Vec3& b) const {
    Vec3 r = a - b;
    for (int k = 0; k < 3; ++k) r[k] -= length_[k] * std::nearbyint(r[k] * inv_length_[k]);
    return r;
  }

 private:
  Vec3 length_;
  Vec3 inv_length_;
};

class CellGrid {
 public:
  // Cells are at least min_cell_um wide on every axis, and no more than about 2N + 27 in all
  // (a sparse set in a large box gets larger cells). Points outside the box on a bounded axis
  // go to the edge cell; non-finite positions go to cell 0.
  void build(const Domain& domain, double min_cell_um, std::span<const Vec3> x);

  std::size_t cells() const { return cell_start_.size() - 1; }
  // slot -> point index: grouped by cell, points in ascending order within a cell.
  std::span<const std::uint32_t> order() const { return order_; }
  std::uint32_t begin(std::size_t cell) const { return cell_start_[cell]; }
  std::uint32_t end(std::size_t cell) const { return cell_start_[cell + 1]; }
  // The distinct cells that differ from `cell` by at most one on each axis (itself
  // included), wrapped on periodic axes. Returns how many were written to `out`.
  int adjacent(std::size_t cell, std::array<std::size_t, 27>& out) const;

 private:
  std::array<int, 3> n_{1, 1, 1};
  std::array<bool, 3> periodic_{true, true, true};
  std::vector<std::uint32_t> cell_start_{0, 0};
  std::vector<std::uint32_t> order_;
};

class NeighbourList {
 public:
  // One chunk of slots [first, last) with its partner lists (CSR: partner[start[i - first]..]).
  struct Chunk {
    std::uint32_t first = 0;
    std::uint32_t last = 0;
    std::vector<std::size_t> start;
    std::vector<std::uint32_t> partner;
    // The slots its pairs touch (its own and its partners') lie in the cyclic window
    // [window_begin, window_begin + window_size) mod N: on a periodic axis the partners of
    // the first cells are the last cells, just behind the first slot cyclically.
    std::uint32_t window_begin = 0;
    std::uint32_t window_size = 0;
    // Position of `slot` in the window (>= window_size: outside); n = number of slots.
    std::uint32_t window_index(std::uint32_t slot, std::size_t n) const {
      return slot >= window_begin ? slot - window_begin
                                  : static_cast<std::uint32_t>(slot + n - window_begin);
    }
  };

  NeighbourList(double cutoff_um, double skin_um);

  // Gathers the positions into slot order and rebuilds when the list is stale: on the first
  // call, when N or the domain changed, or when a point moved more than skin / 2. True if rebuilt.
  bool update(const Domain& domain, std::span<const Vec3> x);

  double cutoff_um() const { return cutoff_um_; }
  double radius_um() const { return cutoff_um_ + skin_um_; }
  std::size_t size() const { return x_slot_.size(); }
  std::span<const std::uint32_t> order() const { return grid_.order(); }
  // point index -> slot, the inverse of order().
  std::span<const std::uint32_t> slot_of() const { return slot_of_; }
  // Positions of the last update, in slot order.
  std::span<const Vec3> x_slot() const { return x_slot_; }
  std::span<const Chunk> chunks() const { return chunks_; }
  std::size_t builds() const { return builds_; }
  std::size_t candidate_pairs() const;

  // Every listed pair (candidates within cutoff + skin at the last build) as point indices.
  template <class F>
  void for_each_candidate(F&& f) const {
    const auto ord = order();
    for (const Chunk& c : chunks_)
      for (std::uint32_t i = c.first; i < c.last; ++i)
        for (std::size_t p = c.start[i - c.first]; p < c.start[i - c.first + 1]; ++p)
          f(ord[i], ord[c.partner[p]]);
  }

 private:
  void rebuild(const Domain& domain, std::span<const Vec3> x);
  void build_chunk(Chunk& c, std::size_t cell0, std::size_t cell1, const MinImage& image) const;

  double cutoff_um_;
  double skin_um_;
  CellGrid grid_;
  Domain domain_;
  std::vector<std::uint32_t> slot_of_;
  std::vector<Vec3> x_slot_;
  std::vector<Vec3> x_built_;  // slot positions when the list was built
  std::vector<Chunk> chunks_;
  std::size_t builds_ = 0;
};

}  // namespace cytosol::particles
