#include "solver/mesh/dihedral_angle.hpp"

#include <cmath>
#include <numbers>

#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {
namespace {

// theta = pi - psi, psi the signed angle from the first outward normal to the
// second about the edge e; atan2 keeps it accurate near flat, and since it is
// invariant under scaling both arguments, atan2(e.(n1 x n2), |e| n1.n2) needs
// no unit edge.
double angle_from_normals(const Vec3& n1, const Vec3& n2, const Vec3& e, double e_len) {
  return std::numbers::pi - std::atan2(e.dot(n1.cross(n2)), e_len * n1.dot(n2));
}

}  // namespace

double dihedral_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 e = c - b;
  return angle_from_normals(twice_area_normal(a, b, c), twice_area_normal(d, c, b), e, e.norm());
}

DihedralGradient dihedral_angle_gradient(const Vec3& a, const Vec3& b, const Vec3& c,
                                         const Vec3& d) {
  const Vec3 n1 = twice_area_normal(a, b, c);
  const Vec3 n2 = twice_area_normal(d, c, b);
  const Vec3 e = c - b;
  const double e2 = e.squaredNorm();
  const double e_len = std::sqrt(e2);
  // A wing moving along its outward normal flattens a convex hinge: the rate is
  // the inverse height of the wing above the edge, |e| / |n|.
  const Vec3 g_a = (e_len / n1.squaredNorm()) * n1;
  const Vec3 g_d = (e_len / n2.squaredNorm()) * n2;
  // Edge vertices follow from invariance under translation and rotation, split
  // by where each wing projects onto the edge.
  const double inv_e2 = 1.0 / e2;
  const double s_a = (a - b).dot(e) * inv_e2;
  const double s_d = (d - b).dot(e) * inv_e2;
  DihedralGradient out;
  out.theta = angle_from_normals(n1, n2, e, e_len);
  out.d_theta = {g_a, -(1.0 - s_a) * g_a - (1.0 - s_d) * g_d, -s_a * g_a - s_d * g_d, g_d};
  return out;
}

}  // namespace cytosol
