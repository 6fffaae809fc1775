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
  const Moments m = moments(x, y, z, !odd_next_, -1);
  Vec3 F;
  for (int a = 0; a < 3; ++a) F[a] = double(last_body_[a]) + double(force(last_set(), a)[node]);
  return {m.rho, (m.j - 0.5 * F) / m.rho};
}

template <class T>
void LbFluid<T>::row_fields(int row, RowFields& out) const {
  const int nx = box_.n()[0], ny = box_.n()[1];
  double* u[3] = {out.ux.data(), out.uy.data(), out.uz.data()};
  if (fields_initial_) {
    for (int x = 0; x < nx; ++x) {
      const NodeFields f = fields(x, row % ny, row / ny);
      out.rho[x] = f.rho;
      for (int a = 0; a < 3; ++a) u[a][x] = f.u[a];
    }
    return;
  }
  row_moments(row, !odd_next_, -1, out.rho.data(), u);  // the momentum j + F/2 goes in u
  const std::int64_t first = box_.row_start(row);
  for (int a = 0; a < 3; ++a) {
    const T* F = force(last_set(), a) + first;
    const double body = last_body_[a];
    for (int x = 0; x < nx; ++x) u[a][x] = (u[a][x] - 0.5 * (body + F[x])) / out.rho[x];
  }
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
