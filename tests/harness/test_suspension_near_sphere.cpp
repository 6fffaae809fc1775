// The drag's near-sphere diagnostics on fields whose answers are known.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "harness/measure/suspension_near_sphere.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::harness;

const Vec3 kCentre(8, 8, 8);
constexpr double kR = 3.0;

// A fluid moving uniformly along x at u_um_us, and DPs in and beyond a 2 um shell.
struct Uniform {
  LatticeUnits units{1.0, 0.05, 1.0};
  std::unique_ptr<Fluid> fluid;
  PointSet dps;
  explicit Uniform(double u_um_us) {
    FluidParams p;
    p.n = {16, 16, 16};
    fluid = make_fluid(p);
    fluid->initialise(1.0, Vec3(units.velocity_to_lattice(u_um_us), 0, 0));
    dps.x = {kCentre + Vec3(kR + 0.5, 0, 0), kCentre + Vec3(0, -kR - 1.5, 0),
             kCentre + Vec3(0, 0, kR + 2.5)};  // the last one beyond the shell
    dps.v.assign(3, Vec3::Zero());
    dps.f.assign(3, Vec3::Zero());
  }
};

TEST(DpLagNearSphere, IsOneForDpsAtRestAndZeroForDpsWithTheFluid) {
  Uniform u(0.004);
  EXPECT_NEAR(dp_lag_near_sphere(*u.fluid, u.units, u.dps, kCentre, kR, 2.0), 1.0, 1e-12);
  u.dps.v[0] = u.dps.v[1] = Vec3(0.004, 0.001, 0);
  u.dps.v[2] = Vec3(-1, 0, 0);  // outside the shell: not counted
  EXPECT_NEAR(dp_lag_near_sphere(*u.fluid, u.units, u.dps, kCentre, kR, 2.0), 0.0, 1e-12);
  u.dps.v[0] = Vec3::Zero();
  EXPECT_NEAR(dp_lag_near_sphere(*u.fluid, u.units, u.dps, kCentre, kR, 2.0), 0.5, 1e-12);
}

TEST(DpLagNearSphere, IsNanWithNoDpInTheShell) {
  Uniform u(0.004);
  EXPECT_TRUE(std::isnan(dp_lag_near_sphere(*u.fluid, u.units, u.dps, kCentre, kR, 0.25)));
}

TEST(DpDensityNearSphere, IsOneInEveryShellOfAUniformSuspension) {
  // One point at random in each cell of a 0.1 um lattice: uniform, without a lattice's
  // aliasing against the shells.
  PointSet dps;
  const double h = 0.1, n_mean = 1.0 / (h * h * h);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> in_cell(0.0, h);
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j)
      for (int k = 0; k < 100; ++k)
        dps.x.emplace_back(3 + i * h + in_cell(rng), 3 + j * h + in_cell(rng),
                           3 + k * h + in_cell(rng));
  const auto rel = dp_density_near_sphere(dps, kCentre, kR, 0.25, 8, n_mean);
  ASSERT_EQ(rel.size(), 8u);
  for (double r : rel) EXPECT_NEAR(r, 1.0, 0.01);
  dps.x = {kCentre + Vec3(kR + 0.1, 0, 0)};
  const auto one = dp_density_near_sphere(dps, kCentre, kR, 0.25, 2, n_mean);
  EXPECT_GT(one[0], 0.0);
  EXPECT_EQ(one[1], 0.0);
}

TEST(DpDensityNearSphere, RefusesAnEmptyProfile) {
  PointSet dps;
  EXPECT_THROW(dp_density_near_sphere(dps, kCentre, kR, 0.0, 4, 1.0), std::invalid_argument);
  EXPECT_THROW(dp_density_near_sphere(dps, kCentre, kR, 0.25, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(dp_density_near_sphere(dps, kCentre, kR, 0.25, 4, 0.0), std::invalid_argument);
}

}  // namespace
