// Node access: the fields an initial condition sets, and indices outside the lattice.
#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/fluid/fluid_cases.hpp"

namespace {

using namespace cytosol;

TEST(Fields, InitialConditionSetsDensityAndVelocity) {
  FluidParams p;
  p.n = {3, 4, 5};
  for (Precision precision : {Precision::f64, Precision::f32}) {
    p.precision = precision;
    auto fluid = make_fluid(p);
    fluid->initialise(1.02, Vec3(0.01, 0.0, -0.02));
    fluid->initialise_node(2, 3, 4, 0.98, Vec3(0.0, 0.03, 0.0));
    EXPECT_NEAR(fluid->density(0, 0, 0), 1.02, 1e-7);
    EXPECT_NEAR((fluid->velocity(1, 2, 3) - Vec3(0.01, 0.0, -0.02)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(fluid->density(2, 3, 4), 0.98, 1e-7);
    EXPECT_NEAR(fluid->mean_velocity(2, 4)[1], 0.03 / 12, 1e-9);
    EXPECT_NEAR(fluid->total_mass(), 1.02 * 59 + 0.98, 1e-5);
  }
}

TEST(Fields, IndicesOutsideTheLatticeThrow) {
  FluidParams p;
  p.n = {3, 4, 5};
  auto fluid = make_fluid(p);
  EXPECT_THROW(fluid->velocity(3, 0, 0), std::out_of_range);
  EXPECT_THROW(fluid->add_force(0, -1, 0, Vec3::Zero()), std::out_of_range);
  EXPECT_THROW(fluid->initialise_node(0, 0, 5, 1.0, Vec3::Zero()), std::out_of_range);
  EXPECT_THROW(fluid->mean_velocity(3, 0), std::out_of_range);
  EXPECT_THROW(fluid->mean_velocity(1, 4), std::out_of_range);
}

}  // namespace
