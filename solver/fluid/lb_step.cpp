// The fused stream-collide sweep (AA pattern, see lb_fluid.hpp).
#include <algorithm>

#include "solver/fluid/lb_fluid.hpp"

namespace cytosol {

// The nodes x .. x + count - 1 of row (y, z), with the locations this sweep reads
// and writes. In the odd sweep these must not cross a periodic seam or change
// which links are bounced: sweep_row() cuts each row at both ends for that.
template <class T>
NodeSpan<T> LbFluid<T>::span(int x, int y, int z, int count) {
  using d3q19::Q;
  NodeSpan<T> s;
  const std::int64_t node = box_.node(x, y, z);
  for (int q = 0; q < Q; ++q) {
    if (!odd_next_) {
      s.pop[q] = population(q) + node;
      s.shift[q] = T(0);
      continue;
    }
    const PullLink link = box_.pull(x, y, z, q);
    s.pop[q] = link.bounced ? population(q) + node : population(d3q19::opposite(q)) + link.node;
    s.shift[q] = T(link.shift);
  }
  const bool forced = row_forced_[node / box_.n()[0]] != 0;
  for (int a = 0; a < 3; ++a) {
    s.force[a] = forced ? arrays_[force_array + a] + node : zero_row_.data();
    s.u[a] = arrays_[u_array + a] + node;
  }
  s.rho = arrays_[rho_array] + node;
  s.count = count;
  return s;
}

template <class T>
void LbFluid<T>::sweep_row(int row) {
  const int nx = box_.n()[0], y = row % box_.n()[1], z = row / box_.n()[1];
  if (!odd_next_ || nx == 1) {
    collide(span(0, y, z, nx), rates_);
  } else {
    // The end nodes are where x-links wrap or bounce; the interior is uniform.
    collide(span(0, y, z, 1), rates_);
    if (nx > 2) collide(span(1, y, z, nx - 2), rates_);
    collide(span(nx - 1, y, z, 1), rates_);
  }
  if (row_forced_[row] != 0) {
    for (int a = force_array; a < force_array + 3; ++a)
      std::fill(arrays_[a] + box_.row_start(row), arrays_[a] + box_.row_start(row + 1), T(0));
    row_forced_[row] = 0;
  }
}

template <class T>
void LbFluid<T>::step() {
#pragma omp parallel for schedule(static) if (threaded())
  for (int row = 0; row < box_.rows(); ++row) sweep_row(row);
  odd_next_ = !odd_next_;
}

template void LbFluid<double>::step();
template void LbFluid<float>::step();

}  // namespace cytosol
