// The rule that c* must close the membrane's triangles (Section 4).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/confinement/edge_rule.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"

namespace cytosol::confinement {
namespace {

// max over the triangle of the distance to the nearest vertex, by sampling.
double sampled_covering_radius(const Vec3& a, const Vec3& b, const Vec3& c) {
  double best = 0.0;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const Vec3 p = a + (b - a) * i / n + (c - a) * j / n;
      best = std::max(best, std::min({(p - a).norm(), (p - b).norm(), (p - c).norm()}));
    }
  return best;
}

TEST(EdgeRule, CoveringRadiusOfKnownTriangles) {
  const double l = 0.4;
  const Vec3 a(0, 0, 0), b(l, 0, 0), c(l / 2, l * std::sqrt(3.0) / 2, 0);
  EXPECT_NEAR(covering_radius_um(a, b, c), l / std::sqrt(3.0), 1e-15);  // equilateral
  EXPECT_NEAR(covering_radius_um(a, b, Vec3(0, 0.3, 0)), 0.25, 1e-15);  // right: hypotenuse / 2
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 20; ++t) {  // acute and obtuse alike
    const Vec3 p(u(rng), u(rng), u(rng)), q(u(rng), u(rng), u(rng)), r(u(rng), u(rng), u(rng));
    EXPECT_NEAR(covering_radius_um(p, q, r), sampled_covering_radius(p, q, r), 5e-3);
    EXPECT_GE(covering_radius_um(p, q, r), sampled_covering_radius(p, q, r) - 1e-12);
  }
}

TEST(EdgeRule, AcceptsThePapersRbcWithTwiceRh) {
  const EdgeRule r = check_edge_rule(make_rbc(), 0.4);  // c* = 2 r_h, r_h = 0.2 um
  EXPECT_TRUE(r.holds) << r.message;
  EXPECT_NEAR(r.mean_edge_um, 0.39, 0.01);  // Section 5.4: 0.4 um
  EXPECT_GT(r.max_edge_um, r.mean_edge_um);
  EXPECT_LT(r.max_gap_um, 0.4);
  EXPECT_NO_THROW(require_edge_rule(make_rbc(), 0.4));
}

TEST(EdgeRule, RejectsACutoffThatLeavesHoles) {
  const Mesh rbc = make_rbc();
  const EdgeRule r = check_edge_rule(rbc, 0.2);
  EXPECT_FALSE(r.holds);
  EXPECT_NE(r.message.find("too small"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("triangle " + std::to_string(r.gap_triangle)), std::string::npos);
  EXPECT_THROW(require_edge_rule(rbc, 0.2), std::invalid_argument);
  // Just above the largest gap holds, just below does not.
  EXPECT_TRUE(check_edge_rule(rbc, r.max_gap_um * (1 + 1e-9)).holds);
  EXPECT_FALSE(check_edge_rule(rbc, r.max_gap_um).holds);
}

TEST(EdgeRule, AcceptsThePapersOuterInteractionBelowTheMeanEdge) {
  // Section 5.2.2: r_h = 0.5 um outside the 304-node sphere, c* = 1.25 r_h < mean edge 0.66 um.
  const EdgeRule r = check_edge_rule(make_sphere(3.0, 304), 0.625);
  EXPECT_TRUE(r.holds) << r.message;
  EXPECT_LT(r.c_star_um, r.mean_edge_um);
}

}  // namespace
}  // namespace cytosol::confinement
