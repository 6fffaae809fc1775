// The fused stream-collide sweep (AA pattern, see lb_fluid.hpp), one row at a time.
#include <algorithm>
#include <array>

#include "solver/fluid/lb_fluid.hpp"

namespace cytosol {
namespace {

// An end node of a row whose true x-link differs from the row's extrapolated one:
// the ghost (or own) location the vector run uses stands in for the true one.
template <class T>
struct EndLink {
  T* run;     // where the run reads and writes
  T* actual;  // the true location of the link
  T shift;    // true moving-wall term minus the run's
};

}  // namespace

template <class T>
typename LbFluid<T>::RunLinks LbFluid<T>::run_links(int y, int z, bool odd) const {
  RunLinks r;
  const std::int64_t site = box_.site(0, y, z);
  for (int q = 0; q < d3q19::Q; ++q) {
    if (!odd) {
      r.slot[q] = q;
      r.site[q] = site;
      r.shift[q] = 0;
      continue;
    }
    const PullLink link = box_.row_pull(0, y, z, q);
    r.slot[q] = link.bounced ? q : d3q19::opposite(q);
    r.site[q] = link.bounced ? site : link.site;
    r.shift[q] = link.shift;
  }
  return r;
}

// The whole row (y, z) as one run, with the locations this sweep reads and writes.
template <class T>
NodeSpan<T> LbFluid<T>::row_span(int y, int z) {
  NodeSpan<T> s;
  const RunLinks links = run_links(y, z, odd_next_);
  for (int q = 0; q < d3q19::Q; ++q) {
    s.pop[q] = population(links.slot[q]) + links.site[q];
    s.shift[q] = T(links.shift[q]);
  }
  const std::int64_t node = box_.node(0, y, z);
  const bool forced = row_forced_[force_set_][node / box_.n()[0]] != 0;
  for (int a = 0; a < 3; ++a) s.force[a] = forced ? force(force_set_, a) + node : zero_row_.data();
  s.count = box_.n()[0];
  return s;
}

template <class T>
void LbFluid<T>::sweep_row(int row) {
  const int y = row % box_.n()[1], z = row / box_.n()[1];
  const NodeSpan<T> run = row_span(y, z);
  if (!odd_next_) {
    collide(run, rates_);
    clear_force(last_set(), row);
    return;
  }
  // The end nodes' x-links that wrap or bounce: the ghost sites hold them for the run.
  std::array<EndLink<T>, 10> ends;
  int count = 0;
  for_each_end_link(y, z, [&](int x, int q, int slot, std::int64_t site, double shift) {
    ends[count++] = {run.pop[q] + x, population(slot) + site, T(shift) - run.shift[q]};
  });
  for (int e = 0; e < count; ++e) *ends[e].run = *ends[e].actual + ends[e].shift;
  collide(run, rates_);
  for (int e = 0; e < count; ++e) *ends[e].actual = *ends[e].run + ends[e].shift;
  clear_force(last_set(), row);
}

// The last step's force, no longer needed once this step collides: the set
// then gathers the step after this one's.
template <class T>
void LbFluid<T>::clear_force(int set, int row) {
  if (row_forced_[set][row] == 0) return;
  for (int a = 0; a < 3; ++a)
    std::fill(force(set, a) + box_.row_start(row), force(set, a) + box_.row_start(row + 1), T(0));
  row_forced_[set][row] = 0;
}

template <class T>
void LbFluid<T>::step() {
#pragma omp parallel for schedule(static) if (threaded())
  for (int row = 0; row < box_.rows(); ++row) sweep_row(row);
  for (int a = 0; a < 3; ++a) last_body_[a] = rates_.body[a];
  force_set_ = last_set();
  odd_next_ = !odd_next_;
  fields_initial_ = false;
  forget_streamed_field();
}

template void LbFluid<double>::step();
template void LbFluid<float>::step();
template LbFluid<double>::RunLinks LbFluid<double>::run_links(int, int, bool) const;
template LbFluid<float>::RunLinks LbFluid<float>::run_links(int, int, bool) const;
template void LbFluid<double>::clear_force(int, int);
template void LbFluid<float>::clear_force(int, int);

}  // namespace cytosol
