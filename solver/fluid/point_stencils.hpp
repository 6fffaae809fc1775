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
#include <omp.h>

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
  // where bit d of c is set, visited in the order of c. The weights sum to 1, each
  // the product (w_x w_y) w_z.
  template <class Visit>
  void for_each_corner(Visit&& visit) const {
    const double w[3][2] = {
        {1.0 - axis[0].t, axis[0].t}, {1.0 - axis[1].t, axis[1].t}, {1.0 - axis[2].t, axis[2].t}};
    const int x[2] = {axis[0].lo, axis[0].hi}, y[2] = {axis[1].lo, axis[1].hi};
    const int z[2] = {axis[2].lo, axis[2].hi};
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) visit(x[i], y[j], z[k], w[0][i] * w[1][j] * w[2][k]);
  }
};

class PointStencils {
 public:
  static constexpr int slab_layers = 2;
  static constexpr int colours = 3;

  // The stencils of points 0 .. count-1, stencil_at(p, out) writing point p's, sorted by slab,
  // then row: ny rows along y, nz layers along z, which wrap when periodic. Stored
  // in that order, so that interpolation and spreading read them in sequence.
  // A stable counting sort in two passes over the points, neither storing a stencil
  // in the caller's order: the first counts each thread's share of every (slab, row)
  // bucket, the second recomputes each stencil and writes it at its place. Each
  // thread writes behind the points of lower index, so the order is that of one
  // thread, for any thread count.
  template <class StencilAt>
  void group_by_slab(std::size_t count, int ny, int nz, bool periodic_z, bool threads,
                     StencilAt&& stencil_at);

  std::size_t size() const { return sorted_.size(); }
  // Entry k in slab order: its stencil, and its point's index in the caller's order.
  const PointStencil& stencil(std::size_t k) const { return sorted_[k]; }
  std::size_t point(std::size_t k) const { return point_[k]; }
  int slabs() const { return static_cast<int>(slab_begin_.size()) - 1; }
  int colour(int slab) const;
  // The entries of a slab: slab_begin(slab) .. slab_begin(slab + 1), by row, each
  // row's in the caller's order.
  std::size_t slab_begin(int slab) const { return slab_begin_[slab]; }
  // visit(begin, end) for the entries of every slab: a colour's slabs concurrently
  // when `threads`, the colours one after the other, so that adding into the
  // stencils' nodes needs no atomics and sums in one fixed order.
  template <class Visit>
  void for_each_slab(bool threads, Visit&& visit) const {
    for (int c = 0; c < colours; ++c) {
#pragma omp parallel for schedule(dynamic) if (threads)
      for (int slab = 0; slab < slabs(); ++slab)
        if (colour(slab) == c) visit(slab_begin(slab), slab_begin(slab + 1));
    }
  }
  // visit(k, end) for every entry k, end the end of its slab, in that order.
  template <class Visit>
  void for_each_by_slab(bool threads, Visit&& visit) const {
    for_each_slab(threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) visit(k, end);
    });
  }

 private:
  // Sets the slab count and colouring for nz layers; returns the slab count.
  int set_slabs(int nz, bool periodic_z);
  static std::uint32_t bucket(const PointStencil& s, int ny) {
    return static_cast<std::uint32_t>(s.axis[2].lo / slab_layers * ny + s.axis[1].lo);
  }

  std::vector<PointStencil> sorted_;
  std::vector<std::size_t> point_;  // caller's index of each sorted entry
  std::vector<std::size_t> slab_begin_;
  std::vector<std::uint32_t> bucket_;  // each point's (slab, row), in the caller's order
  std::vector<std::size_t> next_;      // counting-sort scratch, per thread and bucket
  bool wraps_odd_ = false;             // periodic z with an odd slab count above one
};

template <class StencilAt>
void PointStencils::group_by_slab(std::size_t count, int ny, int nz, bool periodic_z, bool threads,
                                  StencilAt&& stencil_at) {
  const std::size_t buckets = std::size_t(set_slabs(nz, periodic_z)) * ny;
  bucket_.resize(count);
  sorted_.resize(count);
  point_.resize(count);
  const int teams = threads ? omp_get_max_threads() : 1;
  next_.assign(std::size_t(teams) * buckets, 0);
#pragma omp parallel num_threads(teams) if (threads)
  {
    const std::size_t team = omp_get_thread_num(), of = omp_get_num_threads();
    const std::size_t first = count * team / of, last = count * (team + 1) / of;
    std::size_t* next = next_.data() + team * buckets;
    for (std::size_t p = first; p < last; ++p) {
      PointStencil s;
      stencil_at(p, s);
      ++next[bucket_[p] = bucket(s, ny)];
    }
#pragma omp barrier
#pragma omp single
    {
      // Bucket by bucket, each thread's share after those of the threads before it.
      std::size_t start = 0;
      for (std::size_t b = 0; b < buckets; ++b) {
        if (b % ny == 0) slab_begin_[b / ny] = start;
        for (std::size_t t = 0; t < of; ++t) {
          const std::size_t share = next_[t * buckets + b];
          next_[t * buckets + b] = start;
          start += share;
        }
      }
      slab_begin_.back() = start;
    }
    for (std::size_t p = first; p < last; ++p) {
      const std::size_t k = next[bucket_[p]]++;
      stencil_at(p, sorted_[k]);
      point_[k] = p;
    }
  }
}

}  // namespace cytosol
