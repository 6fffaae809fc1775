#pragma once
// The D3Q19 lattice behind the Fluid contract, one implementation templated on
// the storage type (double or float).
//
// Streaming is the AA pattern (Bailey et al. 2009): a single population array,
// updated in place, alternating two sweeps.
//  - even sweep: each node reads its own populations, collides, and writes them
//    back in the opposite slots (f*_q into slot qbar);
//  - odd sweep: each node reads f_q from slot qbar of its upstream node x - c_q,
//    collides, and writes f*_q into slot q of its downstream node x + c_q.
// Both sweeps read and write the same locations, so every cache line brought in
// is written back without a write-allocate, one array suffices, and a node's
// populations always live in that node's own locations (natural slots after an
// odd sweep, swapped after an even one). Walls only enter the odd sweep, where a
// link crossing one reads and writes the node's own slot q instead (halfway
// bounce-back), plus the moving-wall term. Each row is swept as one vector run;
// its two end nodes see their true (wrapped or bounced) x-links through the
// ghost sites of Box, filled before and emptied after the row (lb_step.cpp).
//
// The populations are stored as f_q - w_q (deviation from rest), which keeps
// float storage accurate to ~1e-7 in the deviation rather than in f itself.
//
// The sweep stores no macroscopic fields: rho and u of the last collision follow
// from the populations it wrote, whose momentum is j + F, and the force F it used,
// so u = (sum c f* - F/2) / rho (lb_fields.cpp). That keeps the sweep's traffic at
// the populations alone. The force arrays come in two sets: one gathers the
// coming step's force while the other keeps the last step's for the fields.
#include <cstdint>
#include <vector>

#include "solver/fluid/box.hpp"
#include "solver/fluid/collision.hpp"
#include "solver/fluid/fluid.hpp"
#include "solver/fluid/node_arrays.hpp"

namespace cytosol {

template <class T>
class LbFluid final : public Fluid {
 public:
  explicit LbFluid(const FluidParams& p);

  const FluidParams& params() const override { return params_; }
  void step() override;
  void set_body_force(const Vec3& f) override;
  void add_force(int i, int j, int k, const Vec3& f) override;

  double density(int i, int j, int k) const override;
  Vec3 velocity(int i, int j, int k) const override;
  Vec3 mean_velocity(int axis, int index) const override;
  using Fluid::interpolate_velocity;
  using Fluid::spread_force;
  void interpolate_velocity(const PointStencils& at, std::span<Vec3> u) const override;
  void spread_force(const PointStencils& at, std::span<const Vec3> F) override;
  void exchange(const PointStencils& at, PointExchange& rule) override;

  double total_mass() const override;
  Vec3 total_momentum() const override;
  void initialise(double rho, const Vec3& u) override;
  void initialise_node(int i, int j, int k, double rho, const Vec3& u) override;
  std::string health() const override;

  void save(std::ostream& out) const override;
  void load(std::istream& in) override;

 private:
  // Per-node storage (the populations are per site): two sets of force arrays.
  static constexpr int arrays = 6;
  T* force(int set, int axis) { return arrays_[3 * set + axis]; }
  const T* force(int set, int axis) const { return arrays_[3 * set + axis]; }
  int last_set() const { return 1 - force_set_; }

  // Small lattices sweep on one thread: forking would cost more than the sweep.
  bool threaded() const { return box_.nodes() >= 4096; }
  T* population(int q) { return populations_[q]; }
  const T* population(int q) const { return populations_[q]; }
  // Slot holding population q of a node between sweeps.
  int slot(int q) const { return odd_next_ ? d3q19::opposite(q) : q; }
  void set_equilibrium(std::int64_t node, double rho, const Vec3& u);
  // Where a sweep of parity `odd` reads population q of row (y, z): slot, site of
  // its first node (later nodes follow), and moving-wall term. The end nodes'
  // x-links are extrapolated into the ghost sites (see sweep_row). The same
  // location receives the post-collision population opposite(q), plus the term.
  struct RunLinks {
    int slot[d3q19::Q];
    std::int64_t site[d3q19::Q];
    double shift[d3q19::Q];
  };
  RunLinks run_links(int y, int z, bool odd) const;
  // The true link of one node, also at the row's ends: the location and term.
  struct Linked {
    const T* at;
    double shift;
  };
  Linked linked(int x, int y, int z, int q, bool odd) const;
  // Density and momentum at the locations a sweep of parity `odd` reads, taken as
  // they are (sign +1: the populations that sweep will collide) or as the
  // post-collision populations opposite(q) the last sweep wrote there (sign -1).
  struct Moments {
    double rho;
    Vec3 j;
  };
  Moments moments(int x, int y, int z, bool odd, int sign) const;
  NodeSpan<T> row_span(int y, int z);
  void sweep_row(int row);
  void clear_force(int set, int row);
  std::int64_t checked_node(int i, int j, int k) const;
  double population_value(int q, std::int64_t node) const {
    return population(slot(q))[box_.site_of(node)];
  }
  // rho and u of the last collision (or of the initial condition) at a node, and
  // for the nodes of a whole row (lb_fields.cpp).
  struct NodeFields {
    double rho;
    Vec3 u;
  };
  NodeFields fields(int x, int y, int z) const;
  struct RowFields {
    explicit RowFields(int nx) : rho(nx), ux(nx), uy(nx), uz(nx) {}
    std::vector<double> rho, ux, uy, uz;
  };
  void row_fields(int row, RowFields& out) const;
  // moments() for the nodes of a row: rho[x], and the momentum in j[0..2][x].
  void row_moments(int row, bool odd, int sign, double* rho, double* const j[3]) const;
  // The x-links of row (y, z) whose upstream node lies off the row's ends in an odd
  // sweep (5 at each end, or all 10 of a row one node long): visit(x, q, slot, site,
  // shift) with the location the link truly reads, wrapped or bounced.
  template <class Visit>
  void for_each_end_link(int y, int z, Visit&& visit) const;
  // Velocity j / rho of the populations the next sweep will collide (streamed, before
  // any force of the coming step): what the coupling reads. By axis, then node; a row
  // is computed when a point's stencil first asks for it, and kept until the
  // populations change, so a cell in a large box costs the rows it touches only.
  struct StreamedField {
    const double* axis[3];
    bool complete;  // every row computed: the points need not ask
  };
  // The field for `points` points (not on threads): a dense set (at least a quarter
  // as many points as nodes, as a suspension's one per node) touches nearly every
  // row, which one threaded pass computes; else rows are asked for as needed, which
  // points whose stencils share no row (a colour's slabs, point_stencils.hpp) may do
  // concurrently.
  StreamedField streamed_field(std::size_t points) const;
  void require_streamed_rows(const PointStencil& s) const;
  void compute_streamed_row(int row) const;
  void forget_streamed_field() const;
  Vec3 interpolate(const PointStencil& s, const StreamedField& from) const;
  void spread(const PointStencil& s, const Vec3& f);
  // Spreading on the threads: few points (a sphere's 304 nodes) spread faster than threads fork.
  bool threaded_spread(std::size_t points) const { return threaded() && points >= 4096; }
  // What is wrong at a node, checked cheaply; described in words by describe().
  enum class Fault { none, population, density, mach };
  Fault fault(std::int64_t node, double rho, const Vec3& u) const;
  std::string describe(Fault fault, std::int64_t node, const NodeFields& at) const;

  FluidParams params_;
  Box box_;
  Relaxation<T> rates_;
  NodeArrays<T> populations_;                // deviations f_q - w_q, by site
  NodeArrays<T> arrays_;                     // the two force sets, by node
  int force_set_ = 0;                        // the set gathering the coming step's force
  std::vector<std::uint8_t> row_forced_[2];  // by set: rows whose force holds something
  std::vector<T> zero_row_;                  // the force of a row with none
  T last_body_[3] = {0, 0, 0};               // the body force of the last step
  bool odd_next_ = false;                    // the next sweep is the odd (streaming) one
  // No step since initialise(): each node's populations sit in its own slots
  // (slot(q)) and no force has acted.
  bool fields_initial_ = true;
  mutable std::vector<double> streamed_field_;            // by axis, then node
  mutable std::vector<std::uint8_t> streamed_row_ready_;  // by row: computed since the last sweep
};

template <class T>
template <class Visit>
void LbFluid<T>::for_each_end_link(int y, int z, Visit&& visit) const {
  const int nx = box_.n()[0];
  for (int x : {0, nx - 1}) {
    for (int q = 0; q < d3q19::Q; ++q) {
      const int from = x - d3q19::c[q][0];
      if (from >= 0 && from < nx) continue;  // the row's run has this link right
      const PullLink link = box_.pull(x, y, z, q);
      visit(x, q, link.bounced ? q : d3q19::opposite(q),
            link.bounced ? box_.site(x, y, z) : link.site, link.shift);
    }
    if (nx == 1) break;  // both ends are the same node
  }
}

}  // namespace cytosol
