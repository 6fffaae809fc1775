// The x axis is the one the sweep runs along (rows, their ends); y and z are not.
// A closed cube with a moving lid and a random start, and the same cube with its
// axes permuted (x, y, z) -> (y, z, x), must give permuted flows: row ends, seams,
// edges where a link leaves through two walls, and wall motion all treated alike.
#include <gtest/gtest.h>

#include <random>

#include "tests/fluid/fluid_cases.hpp"

namespace {

using namespace cytosol;

constexpr int n = 6;

// Coordinates and vectors of the permuted cube: old axis a becomes axis (a + 1) % 3.
std::array<int, 3> permuted(int i, int j, int k) { return {k, i, j}; }
Vec3 permuted(const Vec3& v) { return {v[2], v[0], v[1]}; }

TEST(Symmetry, PermutedAxesGivePermutedFlow) {
  for (bool periodic_x : {false, true}) {
    FluidParams p;
    p.n = {n, n, n};
    for (auto& w : p.walls) w.present = true;
    p.walls[0].present = !periodic_x;
    p.walls[2].u_high = {0.02, -0.01, 0.0};
    p.walls[1].u_low = {0.01, 0.0, 0.015};
    FluidParams q = p;
    for (int a = 0; a < 3; ++a) {
      WallPlanes& w = q.walls[(a + 1) % 3];
      w = p.walls[a];
      w.u_low = permuted(p.walls[a].u_low);
      w.u_high = permuted(p.walls[a].u_high);
    }
    auto fluid = make_fluid(p), rotated = make_fluid(q);
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double rho = 1.0 + 0.05 * d(rng);
          const Vec3 u = Vec3(d(rng), d(rng), d(rng)) * 0.03;
          const auto r = permuted(i, j, k);
          fluid->initialise_node(i, j, k, rho, u);
          rotated->initialise_node(r[0], r[1], r[2], rho, permuted(u));
        }
    for (int s = 0; s < 7; ++s) fluid->step(), rotated->step();
    double worst = 0;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const auto r = permuted(i, j, k);
          worst = std::max(
              worst,
              (rotated->velocity(r[0], r[1], r[2]) - permuted(fluid->velocity(i, j, k))).norm());
        }
    EXPECT_LT(worst, 1e-15) << periodic_x;
  }
}

}  // namespace
