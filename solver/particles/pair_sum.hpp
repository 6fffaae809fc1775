#pragma once
// Sums one pair force over a NeighbourList, in parallel and race free.
//
// Each chunk of the half list adds +F to slot i and -F to slot j (the same computed value,
// so Newton's third law holds to the bit) in a buffer of its own that spans the slots it
// touches; the buffers are then summed per slot in chunk order, and each point adds its
// slot's sum (sequential writes: the points are in no spatial order).
// The bits do not depend on the thread count.
//
// A kernel is `Vec3 kernel(const Vec3& r_hat, double d_um, std::uint32_t slot_i,
// std::uint32_t slot_j)`, the force on i (r_hat points from j to i), called for pairs with
// d < cutoff. Pairs closer than 1e-6 cutoff are evaluated at that distance, and exactly
// coincident ones along +x for i: the soft sphere stays finite and the pair separates in a
// deterministic direction.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "solver/core/domain.hpp"
#include "solver/particles/neighbour_list.hpp"

namespace cytosol::particles {

struct PairStats {
  std::size_t pairs = 0;        // pairs closer than the cutoff
  std::size_t close_pairs = 0;  // pairs closer than the `close_um` asked for
  double d_min_um = std::numeric_limits<double>::infinity();  // over the pairs in range
};

class PairSum {
 public:
  template <class Kernel>
  PairStats run(const NeighbourList& list, const Domain& domain, double cutoff_um, double close_um,
                const Kernel& kernel, std::span<Vec3> f_points);

 private:
  // Adds the chunk buffers to the points' forces.
  void scatter(const NeighbourList& list, std::span<Vec3> f_points);

  std::vector<std::vector<Vec3>> buffer_;  // per chunk: its window of slots
  std::vector<Vec3> f_slot_;               // their sum per slot
};

template <class Kernel>
PairStats PairSum::run(const NeighbourList& list, const Domain& domain, double cutoff_um,
                       double close_um, const Kernel& kernel, std::span<Vec3> f_points) {
  const auto chunks = list.chunks();
  const auto x = list.x_slot();
  const std::size_t n = list.size();
  const MinImage image(domain);
  const double rc2 = cutoff_um * cutoff_um;
  const double close2 = close_um * close_um;
  const double d_floor = 1e-6 * cutoff_um;
  buffer_.resize(chunks.size());
  std::vector<PairStats> stats(chunks.size());
  const auto nc = static_cast<std::ptrdiff_t>(chunks.size());
#pragma omp parallel for schedule(dynamic, 1) if (nc > 1)
  for (std::ptrdiff_t t = 0; t < nc; ++t) {
    const NeighbourList::Chunk& c = chunks[t];
    std::vector<Vec3>& buf = buffer_[t];
    buf.assign(c.window_size, Vec3::Zero());
    PairStats st;  // local: neighbouring chunks' stats share a cache line
    double d2_min = std::numeric_limits<double>::infinity();
    for (std::uint32_t i = c.first; i < c.last; ++i) {
      const Vec3 xi = x[i];
      Vec3 fi = Vec3::Zero();
      for (std::size_t p = c.start[i - c.first]; p < c.start[i - c.first + 1]; ++p) {
        const std::uint32_t j = c.partner[p];
        const Vec3 r = image(xi, x[j]);
        const double d2 = r.squaredNorm();
        if (!(d2 < rc2)) continue;
        ++st.pairs;
        if (d2 < close2) ++st.close_pairs;
        d2_min = std::min(d2_min, d2);
        double d = std::sqrt(d2);
        const Vec3 r_hat = d > 0.0 ? Vec3(r / d) : Vec3::UnitX();
        d = std::max(d, d_floor);
        const Vec3 f = kernel(r_hat, d, i, j);
        fi += f;
        buf[c.window_index(j, n)] -= f;
      }
      buf[c.window_index(i, n)] += fi;
    }
    st.d_min_um = std::sqrt(d2_min);
    stats[t] = st;
  }
  scatter(list, f_points);
  PairStats total;
  for (const PairStats& s : stats) {
    total.pairs += s.pairs;
    total.close_pairs += s.close_pairs;
    total.d_min_um = std::min(total.d_min_um, s.d_min_um);
  }
  return total;
}

}  // namespace cytosol::particles
