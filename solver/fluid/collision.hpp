#pragma once
// The collision of a run of consecutive nodes along x: TRT (BGK when the two
// rates are equal) with Guo's second-order forcing, in place on the storage.
//
// Populations are stored as deviations f_q - w_q from the rest state, which
// keeps single precision accurate. Per pair (q, qbar = q + 9) with even part
// f+ = (f_q + f_qbar)/2 and odd part f- = (f_q - f_qbar)/2:
//   f_q*    = f_q    - [w+ (f+ - feq+) - (1 - w+/2) S+] - [w- (f- - feq-) - (1 - w-/2) S-]
//   f_qbar* = f_qbar - [w+ (f+ - feq+) - (1 - w+/2) S+] + [w- (f- - feq-) - (1 - w-/2) S-]
// with Guo's source split the same way, S+ = w (9 (c.u)(c.F) - 3 u.F), S- = 3 w c.F,
// and u = (sum c f + F/2) / rho. Each part relaxes at its own rate and carries its
// own (1 - w/2) factor, which is what makes the force second order for TRT.
#include <cstdint>

#include "solver/fluid/d3q19.hpp"

namespace cytosol {

template <class T>
struct Relaxation {
  T omega_even;  // 1 / tau+, sets the shear viscosity nu = (tau+ - 1/2) / 3
  T omega_odd;   // 1 / tau-
  T body[3];     // uniform force density
};

// `count` consecutive nodes. Population q of the i-th node is read from
// pop[q][i] + shift[q]; the post-collision population p is written to
// pop[opposite(p)][i] + shift[opposite(p)]. The streaming pattern is entirely in
// how pop and shift are chosen (lb_step.cpp); shift carries the moving-wall term.
template <class T>
struct NodeSpan {
  T* pop[d3q19::Q];
  T shift[d3q19::Q];
  const T* force[3];  // force density per node, added to the body force
  int count;
};

namespace collision_detail {

// acc + k x for a lattice velocity component k in {-1, 0, 1}. In the unrolled
// loops below k is a constant and this folds to acc, acc + x or acc - x: under
// IEEE rules the compiler may not drop a 0 * x term by itself, and the zero
// components are nearly half of the D3Q19 sums.
template <class T>
inline T plus(T acc, int k, T x) {
  return k == 0 ? acc : k > 0 ? acc + x : acc - x;
}

// c . (x, y, z) over the nonzero components of c, in the order x, y, z.
template <class T>
inline T dot(const int (&c)[3], T x, T y, T z) {
  if (c[0] != 0) return plus(plus(c[0] > 0 ? x : -x, c[1], y), c[2], z);
  if (c[1] != 0) return plus(c[1] > 0 ? y : -y, c[2], z);
  return c[2] > 0 ? z : -z;
}

// The collision loop; `shifted` adds the moving-wall terms (rows with none skip
// 38 additions per node).
template <bool shifted, class T>
inline void collide_run(const NodeSpan<T>& s, const Relaxation<T>& r) {
  using namespace d3q19;
  T* pop[Q];
  T shift[Q];
  for (int q = 0; q < Q; ++q) {
    pop[q] = s.pop[q];
    shift[q] = s.shift[q];
  }
  const T* fx = s.force[0];
  const T* fy = s.force[1];
  const T* fz = s.force[2];
  const T we = r.omega_even, wo = r.omega_odd;
  const T ge = T(1) - we / T(2), go = T(1) - wo / T(2);

#pragma omp simd
  for (int i = 0; i < s.count; ++i) {
    T f[Q];
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) f[q] = shifted ? pop[q][i] + shift[q] : pop[q][i];

    T drho = f[0], jx = 0, jy = 0, jz = 0;
#pragma GCC unroll 9
    for (int q = 1; q <= pairs; ++q) {
      drho += f[q] + f[q + pairs];
      const T odd = f[q] - f[q + pairs];
      jx = plus(jx, c[q][0], odd);
      jy = plus(jy, c[q][1], odd);
      jz = plus(jz, c[q][2], odd);
    }
    const T Fx = r.body[0] + fx[i], Fy = r.body[1] + fy[i], Fz = r.body[2] + fz[i];
    const T rho = T(1) + drho;
    const T inv_rho = T(1) / rho;
    const T ux = (jx + T(0.5) * Fx) * inv_rho;
    const T uy = (jy + T(0.5) * Fy) * inv_rho;
    const T uz = (jz + T(0.5) * Fz) * inv_rho;
    const T usq = ux * ux + uy * uy + uz * uz;
    const T uF = ux * Fx + uy * Fy + uz * Fz;

    const T feq0 = T(w[0]) * (drho - T(1.5) * rho * usq);
    const T rest = f[0] - we * (f[0] - feq0) - ge * T(w[0]) * T(3) * uF;
    pop[0][i] = shifted ? rest + shift[0] : rest;
#pragma GCC unroll 9
    for (int q = 1; q <= pairs; ++q) {
      const int qbar = q + pairs;
      const T cu = dot(c[q], ux, uy, uz);
      const T cF = dot(c[q], Fx, Fy, Fz);
      const T feq_even = T(w[q]) * (drho + rho * (T(4.5) * cu * cu - T(1.5) * usq));
      const T feq_odd = T(w[q]) * T(3) * rho * cu;
      const T source_even = T(w[q]) * (T(9) * cu * cF - T(3) * uF);
      const T source_odd = T(w[q]) * T(3) * cF;
      const T even = we * (T(0.5) * (f[q] + f[qbar]) - feq_even) - ge * source_even;
      const T odd = wo * (T(0.5) * (f[q] - f[qbar]) - feq_odd) - go * source_odd;
      const T to_qbar = f[q] - even - odd, to_q = f[qbar] - even + odd;
      pop[qbar][i] = shifted ? to_qbar + shift[qbar] : to_qbar;
      pop[q][i] = shifted ? to_q + shift[q] : to_q;
    }
  }
}

}  // namespace collision_detail

template <class T>
inline void collide(const NodeSpan<T>& s, const Relaxation<T>& r) {
  bool shifted = false;
  for (int q = 0; q < d3q19::Q; ++q) shifted |= s.shift[q] != T(0);
  if (shifted)
    collision_detail::collide_run<true>(s, r);
  else
    collision_detail::collide_run<false>(s, r);
}

}  // namespace cytosol
