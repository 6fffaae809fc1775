#include <gtest/gtest.h>

#include <random>

#include "solver/coupling/fluid_side_bound.hpp"

using namespace cytosol;

namespace {
Box periodic_box(int n) {
  FluidParams fp;
  fp.n = {n, n, n};
  return Box(fp);
}
Domain periodic_domain(int n) {
  Domain d;
  d.length_um = Vec3::Constant(n);
  d.periodic = {true, true, true};
  return d;
}
}  // namespace

TEST(FluidSideBound, PointsAtANodeCentreLoadThatNodeWithTheirWholeFriction) {
  const LatticeUnits u(1.0, 0.05, 1.0);
  PointSet p;
  p.x.assign(15, Vec3(2.5, 3.5, 4.5));  // lattice node centres sit at integer + 1/2
  const FrictionSet sets[] = {{&p, 2.0}};
  EXPECT_NEAR(max_node_friction_pg_us(periodic_box(8), periodic_domain(8), u, sets), 30.0, 1e-12);
  EXPECT_NEAR(fluid_side_dt_bound_us(periodic_box(8), periodic_domain(8), u, sets), 1.0 / 30.0,
              1e-12);
}

TEST(FluidSideBound, SumsOverSetsAndFallsWithTheNumberDensity) {
  const LatticeUnits u(1.0, 0.05, 1.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(0.0, 8.0);
  PointSet sparse, dense;
  for (int i = 0; i < 512; ++i) sparse.x.emplace_back(pos(rng), pos(rng), pos(rng));
  for (int i = 0; i < 8 * 512; ++i) dense.x.emplace_back(pos(rng), pos(rng), pos(rng));
  const FrictionSet one[] = {{&sparse, 1.0}}, both[] = {{&sparse, 1.0}, {&dense, 1.0}};
  const double b1 = fluid_side_dt_bound_us(periodic_box(8), periodic_domain(8), u, one);
  const double b2 = fluid_side_dt_bound_us(periodic_box(8), periodic_domain(8), u, both);
  // One point per node on average: the busiest node carries a few; nine per node: about 9 times.
  EXPECT_GT(b1, 0.1);
  EXPECT_LT(b1, 1.0);
  EXPECT_LT(b2, b1 / 4);
}

TEST(FluidSideBound, NoPointsNoBound) {
  const LatticeUnits u(1.0, 0.05, 1.0);
  PointSet none;
  const FrictionSet sets[] = {{&none, 1.0}};
  EXPECT_TRUE(std::isinf(fluid_side_dt_bound_us(periodic_box(4), periodic_domain(4), u, sets)));
}
