#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/coupling/implicit_friction.hpp"
#include "solver/fluid/stencil.hpp"

using namespace cytosol;

TEST(ImplicitFriction, IsTheBareFrictionWhileThePairRelaxesSlowly) {
  EXPECT_NEAR(implicit_gamma(1.0, 1e-6, 1.0, 1.0, 1.0), 1.0, 1e-6);
  EXPECT_EQ(implicit_gamma(2.0, 0.0, 1.0, 1.0, 1.0), 2.0);
}

TEST(ImplicitFriction, ClosesAPairsGapByItsExactDecayInOneStep) {
  // One point alone on one node: the node's load is the point's own gamma. The gap v - u
  // closes by dt gamma_eff (1/m + 1/m_node) per step, which must be 1 - exp(-lambda).
  const double dt = 0.05, m = 2.0, m_node = 1.0;
  for (double gamma : {0.1, 4.52, 11.3, 1e3}) {
    const double lambda = dt * gamma * (1.0 / m + 1.0 / m_node);
    const double closed =
        dt * implicit_gamma(gamma, dt, m, gamma, m_node) * (1.0 / m + 1.0 / m_node);
    EXPECT_NEAR(closed, 1.0 - std::exp(-lambda), 1e-12) << gamma;
    EXPECT_LE(closed, 1.0);  // equal only where exp(-lambda) rounds away
  }
}

TEST(ImplicitFriction, ANodeNeverOvershootsHoweverManyPointsLoadIt) {
  // N points on one node, each gamma: the node closes dt/m_node sum gamma_eff of its gap,
  // below 1 for any N and gamma.
  const double dt = 0.05, m = 1.0, m_node = 1.0;
  for (int n : {1, 15, 1000})
    for (double gamma : {0.5, 4.52, 100.0}) {
      const double load = n * gamma;
      EXPECT_LT(dt / m_node * n * implicit_gamma(gamma, dt, m, load, m_node), 1.0)
          << n << " " << gamma;
    }
}

TEST(NodeLoad, APointAtANodeCentreLoadsThatNodeAloneAndItsNeighboursSeeIt) {
  FluidParams fp;
  fp.n = {4, 4, 4};
  const Box box(fp);
  PointStencils at;
  // Lattice positions: node (1, 2, 3) has its centre at (1.5, 2.5, 3.5).
  locate_points(box, std::vector<Vec3>{{1.5, 2.5, 3.5}, {1.5, 2.5, 3.5}, {1.5, 2.5, 3.5}}, at);
  NodeLoad load;
  load.clear(box);
  load.add(box, at, 2.0, false);
  EXPECT_DOUBLE_EQ(load.heaviest(box, at.stencil(0)), 6.0);
  PointStencils between;
  locate_points(box, std::vector<Vec3>{{2.0, 2.5, 3.5}}, between);  // halfway to node (2, 2, 3)
  EXPECT_DOUBLE_EQ(load.heaviest(box, between.stencil(0)), 6.0);
  PointStencils far;
  locate_points(box, std::vector<Vec3>{{3.5, 0.5, 0.5}}, far);
  EXPECT_DOUBLE_EQ(load.heaviest(box, far.stencil(0)), 0.0);
}

TEST(NodeLoad, SumsTheSameOnThreadsAsOnOne) {
  FluidParams fp;
  fp.n = {8, 8, 8};
  const Box box(fp);
  std::vector<Vec3> x;
  for (int i = 0; i < 6000; ++i)  // a deterministic scatter over the box
    x.emplace_back(std::fmod(i * 0.618034, 8.0), std::fmod(i * 0.414214, 8.0),
                   std::fmod(i * 0.732051, 8.0));
  PointStencils at;
  locate_points(box, x, at);
  NodeLoad one, many;
  one.clear(box), many.clear(box);
  one.add(box, at, 4.52, false);
  many.add(box, at, 4.52, true);
  double total = 0;
  for (std::size_t k = 0; k < at.size(); ++k) {
    EXPECT_EQ(one.heaviest(box, at.stencil(k)), many.heaviest(box, at.stencil(k)));
    total = std::max(total, one.heaviest(box, at.stencil(k)));
  }
  EXPECT_GT(total, 6000 * 4.52 / 512);  // the mean load of a node
}
