#pragma once
// Shared by the confinement tests: brute-force reference sums and point sets.
#include <random>
#include <span>
#include <vector>

#include "solver/confinement/confinement_params.hpp"
#include "solver/core/points.hpp"
#include "solver/mesh/mesh.hpp"

namespace cytosol::confinement::testing_support {

// Sum of U* = a* / d^n* over every DP-node pair closer than c* (nN um).
inline double brute_energy(const ConfinementParams& p, std::span<const Vec3> dps,
                           std::span<const Vec3> nodes) {
  const particles::SoftSphere force = p.force();
  double u = 0.0;
  for (const Vec3& x : dps)
    for (const Vec3& y : nodes) u += force.energy_nN_um((x - y).norm());
  return u;
}

// Points uniform in a ball of `radius` about `centre` (rejection from the cube).
inline std::vector<Vec3> in_ball(std::size_t n, const Vec3& centre, double radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-radius, radius);
  std::vector<Vec3> out;
  while (out.size() < n) {
    const Vec3 p(u(rng), u(rng), u(rng));
    if (p.norm() < radius) out.push_back(centre + p);
  }
  return out;
}

inline PointSet point_set(std::vector<Vec3> x, const char* name) {
  PointSet s;
  s.name = name;
  s.x = std::move(x);
  s.v.assign(s.x.size(), Vec3::Zero());
  s.f.assign(s.x.size(), Vec3::Zero());
  return s;
}

inline Vec3 net(std::span<const Vec3> f) {
  Vec3 s = Vec3::Zero();
  for (const Vec3& v : f) s += v;
  return s;
}

}  // namespace cytosol::confinement::testing_support
