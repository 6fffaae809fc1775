// Node access: the fields an initial condition and a step set, and indices outside the lattice.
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

// A uniform force g accelerates a periodic fluid from rest by g per step, and the
// fields carry half of the last step's: u = (n - 1/2) g after n steps, at either
// sweep parity. The force gathered for the coming step does not show.
TEST(Fields, VelocityCarriesHalfOfTheLastStepsForce) {
  FluidParams p;
  p.n = {4, 3, 5};
  const Vec3 g(1e-5, -2e-5, 3e-6);
  for (Precision precision : {Precision::f64, Precision::f32}) {
    p.precision = precision;
    const double tol = precision == Precision::f64 ? 1e-15 : 1e-11;
    auto fluid = make_fluid(p);
    fluid->set_body_force(g);
    for (int n = 1; n <= 4; ++n) {
      fluid->step();
      const Vec3 expected = (n - 0.5) * g;
      for (int k = 0; k < p.n[2]; ++k)
        for (int j = 0; j < p.n[1]; ++j)
          for (int i = 0; i < p.n[0]; ++i) {
            EXPECT_NEAR((fluid->velocity(i, j, k) - expected).norm(), 0.0, tol) << n;
            EXPECT_NEAR(fluid->density(i, j, k), 1.0, 1e-6) << n;
          }
      for (int axis = 0; axis < 3; ++axis)
        EXPECT_NEAR((fluid->mean_velocity(axis, 1) - expected).norm(), 0.0, tol) << axis;
      EXPECT_NEAR((fluid->total_momentum() - 60.0 * expected).norm(), 0.0, 60 * tol);
      const Vec3 before = fluid->velocity(1, 1, 1);
      fluid->add_force(1, 1, 1, Vec3(1e-3, 0, 0));
      fluid->set_body_force(2 * g);
      EXPECT_EQ(fluid->velocity(1, 1, 1), before);
      fluid->set_body_force(g);
      fluid->add_force(1, 1, 1, Vec3(-1e-3, 0, 0));
    }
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
