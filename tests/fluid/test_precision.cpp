// Float storage against double on the same small flow.
#include <gtest/gtest.h>

#include "tests/fluid/fluid_cases.hpp"

namespace {

using namespace cytosol;

TEST(Precision, FloatFollowsDoubleToOneInAHundredThousand) {
  FluidParams p = test::channel(2, 12, 4, 0.68, Collision::trt);
  p.walls[2].u_high = {0.01, 0.0, 0.0};
  auto reference = make_fluid(p);
  p.precision = Precision::f32;
  auto single = make_fluid(p);
  const Vec3 x[] = {Vec3(1.3, 2.2, 6.1)};
  const Vec3 F[] = {Vec3(0.0, 1e-3, -1e-3)};
  for (Fluid* fluid : {reference.get(), single.get()}) {
    fluid->set_body_force({0.0, 2e-6, 0.0});
    for (int s = 0; s < 200; ++s) {
      fluid->spread_force(x, F);
      fluid->step();
    }
  }
  double diff = 0, scale = 0;
  for (int k = 0; k < 12; ++k)
    for (int i = 0; i < 4; ++i) {
      diff = std::max(diff, (single->velocity(i, 1, k) - reference->velocity(i, 1, k)).norm());
      scale = std::max(scale, reference->velocity(i, 1, k).norm());
      EXPECT_NEAR(single->density(i, 1, k), reference->density(i, 1, k), 1e-6);
    }
  EXPECT_LT(diff, 1e-5 * scale);
}

}  // namespace
