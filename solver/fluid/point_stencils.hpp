#pragma once
// The trilinear stencils of a point set, located once per step and shared by
// interpolation and spreading (Fluid::locate), so both see the same nodes and
// weights and neither repeats the floor/wrap/clamp arithmetic.
//
// Spreading adds into the nodes of every point's stencil. To run it on threads
// without two writing one node, and still sum in one fixed order, the points are
// grouped into slabs by the lower z layer of their stencil: a slab of
// `slab_layers` layers writes those layers and the next one only, so slabs two
// apart never share a node. Slabs are coloured 0, 1 alternately (2 for the last of
// an odd number on a periodic z axis, which wraps onto slab 0); a colour's slabs
// run concurrently, the colours one after the other, each slab's points row by
// row (lower y index) and each row's in the caller's order. Every node thus sums
// its contributions in an order fixed by the points alone: the same for any
// thread count. The stencils are stored in that order, so interpolation and
// spreading walk the lattice, and the stencils, in memory order rather than in
// the caller's, often random, one (a suspension's DPs).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cytosol {

// Along one axis: node indices below and above the point, and the weight of `hi`.
struct AxisStencil {
  int lo, hi;
  double t;
};

struct PointStencil {
  AxisStencil axis[3];

  // visit(x, y, z, weight) for the 8 corners; corner c is `hi` along axis d
  // where bit d of c is set. The weights sum to 1.
  template <class Visit>
  void for_each_corner(Visit&& visit) const {
    for (int corner = 0; corner < 8; ++corner) {
      double weight = 1.0;
      int at[3];
      for (int d = 0; d < 3; ++d) {
        const bool up = (corner >> d & 1) != 0;
        at[d] = up ? axis[d].hi : axis[d].lo;
        weight *= up ? axis[d].t : 1.0 - axis[d].t;
      }
      visit(at[0], at[1], at[2], weight);
    }
  }
};

class PointStencils {
 public:
  static constexpr int slab_layers = 2;
  static constexpr int colours = 3;

  // Filled with one stencil per point, in the caller's order, then grouped.
  std::vector<PointStencil>& by_point() { return by_point_; }
  // Sorts by_point() by slab, then row: ny rows along y, nz layers along z,
  // which wrap when periodic. Stored in that order, so that interpolation and
  // spreading read the stencils in sequence.
  void group_by_slab(int ny, int nz, bool periodic_z);

  std::size_t size() const { return sorted_.size(); }
  // Entry k in slab order: its stencil, and its point's index in the caller's order.
  const PointStencil& stencil(std::size_t k) const { return sorted_[k]; }
  std::size_t point(std::size_t k) const { return point_[k]; }
  int slabs() const { return static_cast<int>(slab_begin_.size()) - 1; }
  int colour(int slab) const;
  // The entries of a slab: slab_begin(slab) .. slab_begin(slab + 1), by row, each
  // row's in the caller's order.
  std::size_t slab_begin(int slab) const { return slab_begin_[slab]; }
  // visit(k, end) for every entry k, end the end of its slab: a colour's slabs
  // concurrently when `threads`, the colours one after the other, so that adding
  // into the stencils' nodes needs no atomics and sums in one fixed order.
  template <class Visit>
  void for_each_by_slab(bool threads, Visit&& visit) const {
    for (int c = 0; c < colours; ++c) {
#pragma omp parallel for schedule(dynamic) if (threads)
      for (int slab = 0; slab < slabs(); ++slab) {
        if (colour(slab) != c) continue;
        const std::size_t end = slab_begin(slab + 1);
        for (std::size_t k = slab_begin(slab); k < end; ++k) visit(k, end);
      }
    }
  }

 private:
  std::vector<PointStencil> by_point_, sorted_;
  std::vector<std::size_t> point_;  // caller's index of each sorted entry
  std::vector<std::size_t> slab_begin_;
  std::vector<std::size_t> next_;  // counting-sort scratch, one per (slab, row)
  bool wraps_odd_ = false;         // periodic z with an odd slab count above one
};

}  // namespace cytosol
