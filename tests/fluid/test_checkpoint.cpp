// A saved lattice resumes bit for bit, at either sweep parity.
#include <gtest/gtest.h>

#include <sstream>

#include "tests/fluid/fluid_cases.hpp"

namespace {

using namespace cytosol;

std::vector<double> snapshot(const Fluid& fluid) {
  std::vector<double> out;
  const auto& n = fluid.params().n;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Vec3 u = fluid.velocity(i, j, k);
        out.insert(out.end(), {fluid.density(i, j, k), u[0], u[1], u[2]});
      }
  return out;
}

TEST(Checkpoint, ResumesBitExactly) {
  for (Precision precision : {Precision::f64, Precision::f32})
    for (int before : {6, 7}) {
      FluidParams p = test::channel(2, 6, 4, 0.9, Collision::trt);
      p.precision = precision;
      p.walls[2].u_high = {0.01, 0.0, 0.0};
      auto fluid = make_fluid(p);
      fluid->set_body_force({0, 1e-5, 0});
      for (int s = 0; s < before; ++s) fluid->step();
      std::stringstream saved;
      fluid->save(saved);
      for (int s = 0; s < 5; ++s) fluid->step();
      const auto expected = snapshot(*fluid);

      auto resumed = make_fluid(p);
      resumed->load(saved);
      for (int s = 0; s < 5; ++s) resumed->step();
      EXPECT_EQ(snapshot(*resumed), expected) << before;
    }
}

TEST(Checkpoint, RefusesAnotherLattice) {
  FluidParams p;
  p.n = {4, 4, 4};
  std::stringstream saved;
  make_fluid(p)->save(saved);
  p.n = {4, 4, 5};
  EXPECT_THROW(make_fluid(p)->load(saved), std::runtime_error);
  std::stringstream truncated(saved.str().substr(0, 100));
  p.n = {4, 4, 4};
  EXPECT_THROW(make_fluid(p)->load(truncated), std::runtime_error);
}

}  // namespace
