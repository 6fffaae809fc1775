#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "solver/mesh/dihedral_angle.hpp"

namespace cytosol {
namespace {

// A hinge on the edge b = 0, c = x_hat; wings at y = +-1 raised or lowered by h.
struct Hinge {
  Vec3 a, b, c, d;
};
Hinge roof(double h) { return {{0.5, 1.0, h}, {0, 0, 0}, {1, 0, 0}, {0.5, -1.0, h}}; }

TEST(DihedralAngle, IsPiWhenFlatBelowPiWhenConvexAbovePiWhenConcave) {
  const auto theta = [](const Hinge& g) { return dihedral_angle(g.a, g.b, g.c, g.d); };
  EXPECT_NEAR(theta(roof(0.0)), std::numbers::pi, 1e-15);
  EXPECT_LT(theta(roof(-0.3)), std::numbers::pi);  // wings down below an outward +z: convex
  EXPECT_GT(theta(roof(0.3)), std::numbers::pi);
  // Wings at 45 degrees below: interior angle pi / 2.
  EXPECT_NEAR(theta({{0.5, 1, -1}, {0, 0, 0}, {1, 0, 0}, {0.5, -1, -1}}), std::numbers::pi / 2,
              1e-14);
}

TEST(DihedralAngle, GradientMatchesCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int trial = 0; trial < 20; ++trial) {
    Hinge g = roof(u(rng));
    for (Vec3* p : {&g.a, &g.b, &g.c, &g.d}) *p += Vec3(u(rng), u(rng), u(rng));
    const DihedralGradient grad = dihedral_angle_gradient(g.a, g.b, g.c, g.d);
    EXPECT_NEAR(grad.theta, dihedral_angle(g.a, g.b, g.c, g.d), 1e-15);
    Vec3* corner[4] = {&g.a, &g.b, &g.c, &g.d};
    const double h = 1e-6;
    for (int v = 0; v < 4; ++v)
      for (int k = 0; k < 3; ++k) {
        const double keep = (*corner[v])[k];
        (*corner[v])[k] = keep + h;
        const double up = dihedral_angle(g.a, g.b, g.c, g.d);
        (*corner[v])[k] = keep - h;
        const double down = dihedral_angle(g.a, g.b, g.c, g.d);
        (*corner[v])[k] = keep;
        EXPECT_NEAR(grad.d_theta[v][k], (up - down) / (2 * h), 1e-8) << "vertex " << v;
      }
  }
}

}  // namespace
}  // namespace cytosol
