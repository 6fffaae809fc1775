// The velocity the IB-DC coupling reads. It must be that of the populations the
// coming collision starts from, without a half-force term: the stored field
// (j + F/2) / rho lags the last force by half of it, and a friction fed back
// through that lag grows instead of damping once a few coupled points share a
// node (a point set of 0.5 points per node at gamma dt / m = 0.05 diverged in a
// few hundred steps; reading the streamed populations, it decays at any
// friction per node up to gamma dt / (rho agrid^3) = 1.5).
// Computed row by row, for the rows the points' stencils touch (a cell in a large
// box asks for few, a suspension for all), each row as one vector run.
#include "solver/fluid/lb_fluid.hpp"

namespace cytosol {

using namespace d3q19;

template <class T>
typename LbFluid<T>::Linked LbFluid<T>::linked(int x, int y, int z, int q, bool odd) const {
  const std::int64_t site = box_.site(x, y, z);
  if (!odd) return {population(q) + site, 0.0};  // natural slots: the odd sweep streamed them in
  const PullLink link = box_.pull(x, y, z, q);
  return link.bounced ? Linked{population(q) + site, link.shift}
                      : Linked{population(opposite(q)) + link.site, 0.0};
}

template <class T>
typename LbFluid<T>::Moments LbFluid<T>::moments(int x, int y, int z, bool odd, int sign) const {
  double rho = 1.0;
  Vec3 j = Vec3::Zero();
  for (int q = 0; q < Q; ++q) {
    const Linked l = linked(x, y, z, q, odd);
    const double f = *l.at + sign * l.shift;
    rho += f;
    j += (sign * f) * Vec3(c[q][0], c[q][1], c[q][2]);
  }
  return {rho, j};
}

template <class T>
void LbFluid<T>::row_moments(int row, bool odd, int sign, double* rho, double* const j[3]) const {
  const int nx = box_.n()[0], ny = box_.n()[1], y = row % ny, z = row / ny;
  const RunLinks links = run_links(y, z, odd);
  const T* pop[Q];
  T shift[Q];
  for (int q = 0; q < Q; ++q) {
    pop[q] = population(links.slot[q]) + links.site[q];
    shift[q] = T(sign * links.shift[q]);
  }
  // Node x from the values at[q][i] (its locations, offset by i).
  const auto node = [&](int x, const T* const* at, const T* term, int i) {
    double r = 1.0, m[3] = {0.0, 0.0, 0.0};
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) {
      const double f = at[q][i] + term[q];
      r += f;
#pragma GCC unroll 3
      for (int a = 0; a < 3; ++a) m[a] += (sign * c[q][a]) * f;
    }
    rho[x] = r, j[0][x] = m[0], j[1][x] = m[1], j[2][x] = m[2];
  };
  // The interior of the row in one vector loop.
#pragma omp simd
  for (int x = 1; x < nx - 1; ++x) node(x, pop, shift, x);
  // The end nodes read the run's locations too, but for the x-links that wrap or
  // bounce in an odd sweep (even sweeps read every node's own slots).
  const T* end_pop[2][Q];
  T end_shift[2][Q];
  for (int e = 0; e < 2; ++e)
    for (int q = 0; q < Q; ++q) end_pop[e][q] = pop[q] + e * (nx - 1), end_shift[e][q] = shift[q];
  if (odd)
    for_each_end_link(y, z, [&](int x, int q, int slot, std::int64_t site, double term) {
      const int e = x == 0 ? 0 : 1;
      end_pop[e][q] = population(slot) + site;
      end_shift[e][q] = T(sign * term);
    });
  node(0, end_pop[0], end_shift[0], 0);
  if (nx > 1) node(nx - 1, end_pop[1], end_shift[1], 0);
}

template <class T>
typename LbFluid<T>::StreamedField LbFluid<T>::streamed_field(std::size_t points) const {
  const std::int64_t nodes = box_.nodes();
  if (streamed_field_.empty()) {
    streamed_field_.resize(3 * nodes);
    streamed_row_ready_.assign(box_.rows(), 0);
  }
  const bool complete = 4 * std::int64_t(points) >= nodes;
  if (complete) {
#pragma omp parallel for schedule(static) if (threaded())
    for (int row = 0; row < box_.rows(); ++row)
      if (streamed_row_ready_[row] == 0) compute_streamed_row(row);
  }
  const double* field = streamed_field_.data();
  return {{field, field + nodes, field + 2 * nodes}, complete};
}

template <class T>
void LbFluid<T>::compute_streamed_row(int row) const {
  const int nx = box_.n()[0];
  thread_local std::vector<double> rho;
  rho.resize(nx);
  const std::int64_t first = box_.row_start(row), nodes = box_.nodes();
  double* const u[3] = {streamed_field_.data() + first, streamed_field_.data() + nodes + first,
                        streamed_field_.data() + 2 * nodes + first};
  row_moments(row, odd_next_, +1, rho.data(), u);
  for (int a = 0; a < 3; ++a)
    for (int x = 0; x < nx; ++x) u[a][x] /= rho[x];
  streamed_row_ready_[row] = 1;
}

template <class T>
void LbFluid<T>::require_streamed_rows(const PointStencil& s) const {
  const int ny = box_.n()[1];
  for (int z : {s.axis[2].lo, s.axis[2].hi})
    for (int y : {s.axis[1].lo, s.axis[1].hi})
      if (streamed_row_ready_[y + ny * z] == 0) compute_streamed_row(y + ny * z);
}

template <class T>
void LbFluid<T>::forget_streamed_field() const {
  std::fill(streamed_row_ready_.begin(), streamed_row_ready_.end(), 0);
}

template LbFluid<double>::Linked LbFluid<double>::linked(int, int, int, int, bool) const;
template LbFluid<float>::Linked LbFluid<float>::linked(int, int, int, int, bool) const;
template LbFluid<double>::Moments LbFluid<double>::moments(int, int, int, bool, int) const;
template LbFluid<float>::Moments LbFluid<float>::moments(int, int, int, bool, int) const;
template void LbFluid<double>::row_moments(int, bool, int, double*, double* const[3]) const;
template void LbFluid<float>::row_moments(int, bool, int, double*, double* const[3]) const;
template LbFluid<double>::StreamedField LbFluid<double>::streamed_field(std::size_t) const;
template LbFluid<float>::StreamedField LbFluid<float>::streamed_field(std::size_t) const;
template void LbFluid<double>::require_streamed_rows(const PointStencil&) const;
template void LbFluid<float>::require_streamed_rows(const PointStencil&) const;
template void LbFluid<double>::forget_streamed_field() const;
template void LbFluid<float>::forget_streamed_field() const;

}  // namespace cytosol
