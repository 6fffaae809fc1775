// The macroscopic fields of the last collision, from the populations it wrote and
// the force it used (the sweep stores none, lb_fluid.hpp). A sweep of either
// parity writes f*_opposite(q) where that parity reads f_q, so the last sweep's
// read locations hold the post-collision populations; their momentum is
// rho u + F/2, which gives u back without the pre-collision state.
#include <sstream>
#include <stdexcept>

#include "solver/fluid/lb_fluid.hpp"

namespace cytosol {

using namespace d3q19;

template <class T>
typename LbFluid<T>::NodeFields LbFluid<T>::fields(int x, int y, int z) const {
  const std::int64_t node = box_.node(x, y, z);
  double rho = 1.0;
  Vec3 j = Vec3::Zero();
  if (fields_initial_) {
    for (int q = 0; q < Q; ++q) {
      const double f = population_value(q, node);
      rho += f;
      j += f * Vec3(c[q][0], c[q][1], c[q][2]);
    }
    return {rho, j / rho};
  }
  for (int q = 0; q < Q; ++q) {
    const Linked l = linked(x, y, z, q, !odd_next_);
    const double f_post = *l.at - l.shift;  // population opposite(q) after the collision
    rho += f_post;
    j -= f_post * Vec3(c[q][0], c[q][1], c[q][2]);
  }
  Vec3 F;
  for (int a = 0; a < 3; ++a) F[a] = double(last_body_[a]) + double(force(last_set(), a)[node]);
  return {rho, (j - 0.5 * F) / rho};
}

template <class T>
void LbFluid<T>::row_fields(int row, RowFields& out) const {
  const int nx = box_.n()[0], ny = box_.n()[1], y = row % ny, z = row / ny;
  double *rho = out.rho.data(), *ux = out.ux.data(), *uy = out.uy.data(), *uz = out.uz.data();
  auto node_by_node = [&](int x) {
    const NodeFields f = fields(x, y, z);
    rho[x] = f.rho, ux[x] = f.u[0], uy[x] = f.u[1], uz[x] = f.u[2];
  };
  if (fields_initial_) {
    for (int x = 0; x < nx; ++x) node_by_node(x);
    return;
  }
  const RunLinks links = run_links(y, z, !odd_next_);
  const T* pop[Q];
  double shift[Q];
  for (int q = 0; q < Q; ++q) {
    pop[q] = population(links.slot[q]) + links.site[q];
    shift[q] = links.shift[q];
  }
  const std::int64_t first = box_.row_start(row);
  const T* Fx = force(last_set(), 0) + first;
  const T* Fy = force(last_set(), 1) + first;
  const T* Fz = force(last_set(), 2) + first;
  const double bx = last_body_[0], by = last_body_[1], bz = last_body_[2];
  // The interior in one vector loop; the end nodes' x-links wrap or bounce.
#pragma omp simd
  for (int x = 1; x < nx - 1; ++x) {
    double r = 1.0, j[3] = {0.0, 0.0, 0.0};
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) {
      const double f_post = pop[q][x] - shift[q];
      r += f_post;
#pragma GCC unroll 3
      for (int a = 0; a < 3; ++a) j[a] -= c[q][a] * f_post;
    }
    rho[x] = r;
    ux[x] = (j[0] - 0.5 * (bx + Fx[x])) / r;
    uy[x] = (j[1] - 0.5 * (by + Fy[x])) / r;
    uz[x] = (j[2] - 0.5 * (bz + Fz[x])) / r;
  }
  node_by_node(0);
  if (nx > 1) node_by_node(nx - 1);
}

template <class T>
double LbFluid<T>::density(int i, int j, int k) const {
  checked_node(i, j, k);
  return fields(i, j, k).rho;
}

template <class T>
Vec3 LbFluid<T>::velocity(int i, int j, int k) const {
  checked_node(i, j, k);
  return fields(i, j, k).u;
}

template <class T>
Vec3 LbFluid<T>::mean_velocity(int axis, int index) const {
  const auto& n = box_.n();
  if (axis < 0 || axis > 2 || index < 0 || index >= n[axis]) {
    std::ostringstream msg;
    msg << "fluid: no plane " << index << " normal to axis " << axis;
    throw std::out_of_range(msg.str());
  }
  Vec3 sum = Vec3::Zero();
  if (axis == 0) {
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y) sum += fields(index, y, z).u;
    return sum / (double(n[1]) * n[2]);
  }
  // Planes normal to y or z are made of whole rows.
  RowFields b(n[0]);
  const int other = axis == 1 ? 2 : 1;
  for (int i = 0; i < n[other]; ++i) {
    const int y = axis == 1 ? index : i, z = axis == 1 ? i : index;
    row_fields(y + n[1] * z, b);
    for (int x = 0; x < n[0]; ++x) sum += Vec3(b.ux[x], b.uy[x], b.uz[x]);
  }
  return sum / (double(n[0]) * n[other]);
}

template <class T>
double LbFluid<T>::total_mass() const {
  double sum = 0;
#pragma omp parallel if (threaded()) reduction(+ : sum)
  {
    RowFields b(box_.n()[0]);
#pragma omp for schedule(static)
    for (int row = 0; row < box_.rows(); ++row) {
      row_fields(row, b);
      for (double r : b.rho) sum += r;
    }
  }
  return sum;
}

template <class T>
Vec3 LbFluid<T>::total_momentum() const {
  double jx = 0, jy = 0, jz = 0;
#pragma omp parallel if (threaded()) reduction(+ : jx, jy, jz)
  {
    RowFields b(box_.n()[0]);
#pragma omp for schedule(static)
    for (int row = 0; row < box_.rows(); ++row) {
      row_fields(row, b);
      for (std::size_t x = 0; x < b.rho.size(); ++x) {
        jx += b.rho[x] * b.ux[x];
        jy += b.rho[x] * b.uy[x];
        jz += b.rho[x] * b.uz[x];
      }
    }
  }
  return {jx, jy, jz};
}

template LbFluid<double>::NodeFields LbFluid<double>::fields(int, int, int) const;
template LbFluid<float>::NodeFields LbFluid<float>::fields(int, int, int) const;
template void LbFluid<double>::row_fields(int, RowFields&) const;
template void LbFluid<float>::row_fields(int, RowFields&) const;
template double LbFluid<double>::density(int, int, int) const;
template double LbFluid<float>::density(int, int, int) const;
template Vec3 LbFluid<double>::velocity(int, int, int) const;
template Vec3 LbFluid<float>::velocity(int, int, int) const;
template Vec3 LbFluid<double>::mean_velocity(int, int) const;
template Vec3 LbFluid<float>::mean_velocity(int, int) const;
template double LbFluid<double>::total_mass() const;
template double LbFluid<float>::total_mass() const;
template Vec3 LbFluid<double>::total_momentum() const;
template Vec3 LbFluid<float>::total_momentum() const;

}  // namespace cytosol
