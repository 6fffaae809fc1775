// The DPs' room inside a cell: the volume their centres can reach free of the inner repulsion.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "solver/confinement/accessible_volume.hpp"
#include "solver/confinement/edge_rule.hpp"
#include "solver/core/ball.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol::confinement {
namespace {

TEST(AccessibleVolume, WithoutACutoffItIsTheCellsVolume) {
  const Mesh m = make_sphere(3.0, 1002);
  const double v = area_and_volume(m).volume_um3;
  EXPECT_NEAR(accessible_volume_um3(m.nodes, m.triangles, 0.0, 0.05) / v, 1.0, 0.01);
}

// A centre at r < R sees its nearest node at sqrt((R - r)^2 + s^2), s <= the largest
// covering radius rho: the reachable ball's radius lies between R - c* and
// R - sqrt(c*^2 - rho^2).
TEST(AccessibleVolume, InASphereItIsTheBallTheCutoffLeaves) {
  const double R = 3.0, c_star = 1.0;
  const Mesh m = make_sphere(R, 1002);
  const double rho = largest_hole(m.nodes, m.triangles).radius_um;
  const double v = accessible_volume_um3(m.nodes, m.triangles, c_star, 0.05);
  EXPECT_GT(v, 0.99 * ball_volume(R - c_star));
  EXPECT_LT(v, 1.01 * ball_volume(R - std::sqrt(c_star * c_star - rho * rho)));
}

TEST(AccessibleVolume, ShrinksAsTheCutoffGrows) {
  const Mesh m = make_sphere(3.0, 302);
  double last = accessible_volume_um3(m.nodes, m.triangles, 0.2, 0.1);
  for (double c_star : {0.4, 0.6, 0.8}) {
    const double v = accessible_volume_um3(m.nodes, m.triangles, c_star, 0.1);
    EXPECT_LT(v, last) << "c* " << c_star;
    last = v;
  }
}

TEST(AccessibleVolume, RejectsABadGridOrCutoff) {
  const Mesh m = make_sphere(3.0, 302);
  EXPECT_THROW(accessible_volume_um3(m.nodes, m.triangles, 0.4, 0.0), std::invalid_argument);
  EXPECT_THROW(accessible_volume_um3(m.nodes, m.triangles, -0.1, 0.05), std::invalid_argument);
}

}  // namespace
}  // namespace cytosol::confinement
