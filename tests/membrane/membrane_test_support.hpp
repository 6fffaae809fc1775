#pragma once
// Shared by the membrane tests: meshes, one coefficient set per OIF term, random
// perturbations, and force sums.
#include <Eigen/Geometry>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "solver/membrane/membrane_model.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"

namespace cytosol::testing_support {

struct Term {
  std::string name;
  MembraneParams params;
};

// Each term alone, with a unit coefficient.
inline std::vector<Term> each_term() {
  auto only = [](double MembraneParams::*k) {
    MembraneParams p;
    p.*k = 1.0;
    return p;
  };
  return {{"stretching", only(&MembraneParams::k_s)},
          {"linear_stretching", only(&MembraneParams::k_slin)},
          {"bending", only(&MembraneParams::k_b)},
          {"local_area", only(&MembraneParams::k_al)},
          {"global_area", only(&MembraneParams::k_ag)},
          {"volume", only(&MembraneParams::k_v)},
          {"viscosity", only(&MembraneParams::k_visc)}};
}

struct NamedMesh {
  std::string name;
  Mesh mesh;
};

inline std::vector<NamedMesh> small_meshes() {
  return {{"sphere_162", make_sphere(3.0, 162)},
          {"sphere_304", make_sphere(3.0, 304)},
          {"rbc_92", make_rbc(92)}};
}

// Each coordinate moved uniformly in [-amplitude, amplitude].
inline std::vector<Vec3> perturbed(std::span<const Vec3> x, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  std::vector<Vec3> out(x.begin(), x.end());
  for (Vec3& p : out) p += Vec3(u(rng), u(rng), u(rng));
  return out;
}

inline std::vector<Vec3> random_vectors(std::size_t n, double amplitude, unsigned seed) {
  return perturbed(std::vector<Vec3>(n, Vec3::Zero()), amplitude, seed);
}

inline std::vector<Vec3> forces(const MembraneModel& model, std::span<const Vec3> x,
                                std::span<const Vec3> v) {
  std::vector<Vec3> f(x.size(), Vec3::Zero());
  model.add_forces(x, v, f);
  return f;
}

inline Vec3 net_force(std::span<const Vec3> f) {
  Vec3 s = Vec3::Zero();
  for (const Vec3& fi : f) s += fi;
  return s;
}

inline Vec3 net_torque(std::span<const Vec3> x, std::span<const Vec3> f) {
  Vec3 s = Vec3::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) s += x[i].cross(f[i]);
  return s;
}

inline double max_norm(std::span<const Vec3> f) {
  double m = 0.0;
  for (const Vec3& fi : f) m = std::max(m, fi.norm());
  return m;
}

}  // namespace cytosol::testing_support
