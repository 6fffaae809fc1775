#pragma once
// Dihedral angle at the edge b-c shared by triangles (a, b, c) and (d, c, b),
// both counter-clockwise seen from outside (the OIF bending bond: edge B-C,
// wings A and D). theta = pi when flat, below pi where the surface is convex,
// above pi where concave; theta lies in (0, 2 pi).
// Inline: the gradient sits in bending's loop over the edges.
#include <array>
#include <cmath>
#include <numbers>

#include "solver/core/vec.hpp"
#include "solver/mesh/atan2_octant.hpp"
#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {

// theta = pi - psi, psi the signed angle from the first outward normal to the
// second about the edge e; atan2 keeps it accurate near flat, and since it is
// invariant under scaling both arguments, atan2(e.(n1 x n2), |e| n1.n2) needs
// no unit edge.
inline double angle_from_normals(const Vec3& n1, const Vec3& n2, const Vec3& e, double e_len) {
  return std::numbers::pi - atan2_octant(e.dot(n1.cross(n2)), e_len * n1.dot(n2));
}

inline double dihedral_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 e = c - b;
  return angle_from_normals(twice_area_normal(a, b, c), twice_area_normal(d, c, b), e, e.norm());
}

struct DihedralGradient {
  double theta;
  std::array<Vec3, 4> d_theta;  // d theta / d x for a, b, c, d
};

// What the membrane computes once and shares: the wings' twice-area normals n1 of (a, b, c)
// and n2 of (d, c, b) with 1 / |n|^2 of each (once per triangle, for its three hinges), and
// the edge's length |c - b| (once per edge, with stretching).
struct HingeParts {
  const Vec3& n1;
  const Vec3& n2;
  double inv_n1_sq, inv_n2_sq, e_len;
};

// The angle and its exact gradient (undefined for a degenerate triangle).
inline DihedralGradient dihedral_angle_gradient(const Vec3& a, const Vec3& b, const Vec3& c,
                                                const Vec3& d, const HingeParts& h) {
  const Vec3 e = c - b;
  // A wing moving along its outward normal flattens a convex hinge: the rate is
  // the inverse height of the wing above the edge, |e| / |n|.
  const Vec3 g_a = (h.e_len * h.inv_n1_sq) * h.n1;
  const Vec3 g_d = (h.e_len * h.inv_n2_sq) * h.n2;
  // Edge vertices follow from invariance under translation and rotation, split
  // by where each wing projects onto the edge.
  const double inv_e2 = 1.0 / e.squaredNorm();
  const double s_a = (a - b).dot(e) * inv_e2;
  const double s_d = (d - b).dot(e) * inv_e2;
  return {angle_from_normals(h.n1, h.n2, e, h.e_len),
          {g_a, -(1.0 - s_a) * g_a - (1.0 - s_d) * g_d, -s_a * g_a - s_d * g_d, g_d}};
}

inline DihedralGradient dihedral_angle_gradient(const Vec3& a, const Vec3& b, const Vec3& c,
                                                const Vec3& d) {
  const Vec3 n1 = twice_area_normal(a, b, c), n2 = twice_area_normal(d, c, b);
  return dihedral_angle_gradient(
      a, b, c, d, {n1, n2, 1.0 / n1.squaredNorm(), 1.0 / n2.squaredNorm(), (c - b).norm()});
}

}  // namespace cytosol
