// The velocity the IB-DC coupling reads. It must be that of the populations the
// coming collision starts from, without a half-force term: the stored field
// (j + F/2) / rho lags the last force by half of it, and a friction fed back
// through that lag grows instead of damping once a few coupled points share a
// node (a point set of 0.5 points per node at gamma dt / m = 0.05 diverged in a
// few hundred steps; reading the streamed populations, it decays at any
// friction per node up to gamma dt / (rho agrid^3) = 1.5).
// Computed at the nodes asked for when the points are few (a sphere in a large
// box), or for the whole lattice in one pass when they are many (a suspension).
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
void LbFluid<T>::row_moments(int row, bool odd, int sign, RowFields& out) const {
  const int nx = box_.n()[0], ny = box_.n()[1], y = row % ny, z = row / ny;
  const RunLinks links = run_links(y, z, odd);
  const T* pop[Q];
  T shift[Q];
  for (int q = 0; q < Q; ++q) {
    pop[q] = population(links.slot[q]) + links.site[q];
    shift[q] = T(sign * links.shift[q]);
  }
  double *rho = out.rho.data(), *jx = out.ux.data(), *jy = out.uy.data(), *jz = out.uz.data();
  // The interior of the row in one vector loop; the end nodes' x-links wrap or bounce.
#pragma omp simd
  for (int x = 1; x < nx - 1; ++x) {
    double r = 1.0, j[3] = {0.0, 0.0, 0.0};
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) {
      const double f = pop[q][x] + shift[q];
      r += f;
#pragma GCC unroll 3
      for (int a = 0; a < 3; ++a) j[a] += (sign * c[q][a]) * f;
    }
    rho[x] = r, jx[x] = j[0], jy[x] = j[1], jz[x] = j[2];
  }
  for (int x : {0, nx - 1}) {
    const Moments m = moments(x, y, z, odd, sign);
    rho[x] = m.rho, jx[x] = m.j[0], jy[x] = m.j[1], jz[x] = m.j[2];
  }
}

template <class T>
Vec3 LbFluid<T>::streamed_velocity(int x, int y, int z) const {
  const Moments m = moments(x, y, z, odd_next_, +1);
  return m.j / m.rho;
}

template <class T>
const double* LbFluid<T>::streamed_velocity_field(int axis) const {
  const std::int64_t nodes = box_.nodes();
  if (!streamed_field_valid_) {
    streamed_field_.resize(3 * nodes);
    double* const out = streamed_field_.data();
    const int nx = box_.n()[0];
#pragma omp parallel if (threaded())
    {
      RowFields m(nx);
#pragma omp for schedule(static)
      for (int row = 0; row < box_.rows(); ++row) {
        row_moments(row, odd_next_, +1, m);
        const std::int64_t first = box_.row_start(row);
        for (int x = 0; x < nx; ++x) {
          out[first + x] = m.ux[x] / m.rho[x];
          out[nodes + first + x] = m.uy[x] / m.rho[x];
          out[2 * nodes + first + x] = m.uz[x] / m.rho[x];
        }
      }
    }
    streamed_field_valid_ = true;
  }
  return streamed_field_.data() + axis * nodes;
}

template const double* LbFluid<double>::streamed_velocity_field(int) const;
template const double* LbFluid<float>::streamed_velocity_field(int) const;
template Vec3 LbFluid<double>::streamed_velocity(int, int, int) const;
template LbFluid<double>::Linked LbFluid<double>::linked(int, int, int, int, bool) const;
template LbFluid<float>::Linked LbFluid<float>::linked(int, int, int, int, bool) const;
template LbFluid<double>::Moments LbFluid<double>::moments(int, int, int, bool, int) const;
template LbFluid<float>::Moments LbFluid<float>::moments(int, int, int, bool, int) const;
template void LbFluid<double>::row_moments(int, bool, int, RowFields&) const;
template void LbFluid<float>::row_moments(int, bool, int, RowFields&) const;
template Vec3 LbFluid<float>::streamed_velocity(int, int, int) const;

}  // namespace cytosol
