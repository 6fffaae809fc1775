#pragma once
// A set of massive points moved by the velocity-Verlet integrator of the scene:
// membrane nodes of one or more cells, or a suspension of dissipative particles.
// Simulation units throughout: um, um/us, nN, pg.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/core/vec.hpp"

namespace cytosol {

struct PointSet {
  std::string name;
  std::vector<Vec3> x;  // position, um
  std::vector<Vec3> v;  // velocity, um/us
  std::vector<Vec3> f;  // force of the current step, nN
  double mass_pg = 1.0;
  // Points held in place (the stationary wall layers of Section 5.2.1); empty means none.
  std::vector<std::uint8_t> fixed;

  std::size_t size() const { return x.size(); }
  bool is_fixed(std::size_t i) const { return !fixed.empty() && fixed[i] != 0; }
  void resize(std::size_t n) {
    x.resize(n, Vec3::Zero());
    v.resize(n, Vec3::Zero());
    f.resize(n, Vec3::Zero());
  }
};

}  // namespace cytosol
