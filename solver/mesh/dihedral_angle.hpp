#pragma once
// Dihedral angle at the edge b-c shared by triangles (a, b, c) and (d, c, b),
// both counter-clockwise seen from outside (the OIF bending bond: edge B-C,
// wings A and D). theta = pi when flat, below pi where the surface is convex,
// above pi where concave; theta lies in (0, 2 pi).
#include <array>

#include "solver/core/vec.hpp"

namespace cytosol {

double dihedral_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

struct DihedralGradient {
  double theta;
  std::array<Vec3, 4> d_theta;  // d theta / d x for a, b, c, d
};

// The angle and its exact gradient (undefined for a degenerate triangle).
DihedralGradient dihedral_angle_gradient(const Vec3& a, const Vec3& b, const Vec3& c,
                                         const Vec3& d);

}  // namespace cytosol
