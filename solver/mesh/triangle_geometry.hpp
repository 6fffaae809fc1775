#pragma once
// Geometry of one triangle (a, b, c), counter-clockwise seen from outside.
// Inline: these sit in the inner loops of the membrane forces.
#include <Eigen/Geometry>  // cross products (solver/core/vec.hpp has only Eigen/Core)

#include "solver/core/vec.hpp"

namespace cytosol {

// (b - a) x (c - a): outward normal with length twice the area.
inline Vec3 twice_area_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b - a).cross(c - a);
}

inline double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * twice_area_normal(a, b, c).norm();
}

// Gradient of the area with respect to vertex a: half the opposite edge b -> c
// turned in-plane away from it, 0.5 n_hat x (c - b).
inline Vec3 triangle_area_gradient(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * twice_area_normal(a, b, c).normalized().cross(c - b);
}

}  // namespace cytosol
