// The fluid's velocity at coupled points, on fields whose answers are known.
#include <gtest/gtest.h>

#include <vector>

#include "harness/measure/fluid_at_points.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::harness;

struct Box16 {
  LatticeUnits units{1.0, 0.05, 1.0};
  std::unique_ptr<Fluid> fluid;
  Box16() {
    FluidParams p;
    p.n = {16, 16, 16};
    fluid = make_fluid(p);
  }
};

TEST(MeanFluidVelocityX, ReadsAUniformFlow) {
  Box16 b;
  b.fluid->initialise(1.0, Vec3(b.units.velocity_to_lattice(0.003), 0, 0));
  const std::vector<Vec3> x = {{4.3, 5.1, 8.7}, {10.2, 2.5, 3.3}};
  EXPECT_NEAR(mean_fluid_velocity_x(*b.fluid, b.units, x), 0.003, 1e-15);
  EXPECT_EQ(mean_fluid_velocity_x(*b.fluid, b.units, {}), 0.0);
}

TEST(MeanFluidVelocityX, AveragesAShearFlowOverThePoints) {
  // u_x = g y on the nodes: one node apart in y the reading differs by g, and two points
  // symmetric about a plane read that plane's velocity (trilinear weights are exact for it).
  Box16 b;
  const double g_lb = 1e-4;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j)
      for (int k = 0; k < 16; ++k) b.fluid->initialise_node(i, j, k, 1.0, Vec3(g_lb * j, 0, 0));
  const double g = b.units.velocity_from_lattice(g_lb);
  const std::vector<Vec3> at5 = {{6.2, 5.0, 7.4}}, at6 = {{6.2, 6.0, 7.4}};
  const double u5 = mean_fluid_velocity_x(*b.fluid, b.units, at5);
  EXPECT_NEAR(mean_fluid_velocity_x(*b.fluid, b.units, at6) - u5, g, 1e-12);
  const std::vector<Vec3> about6 = {{3.0, 5.25, 2.0}, {11.0, 6.75, 9.5}};
  EXPECT_NEAR(mean_fluid_velocity_x(*b.fluid, b.units, about6), u5 + g, 1e-12);
}

}  // namespace
