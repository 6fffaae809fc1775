// tau from 0.5001 to 3 and lattice Mach numbers up to 0.3: a Couette channel driven by a
// moving wall, BGK and TRT, started from a random 3D velocity field (Mach 0.02 per node) so
// that every lattice mode, not only the shear profile, is excited. Bounded: the maximum
// principle holds (every |u| within the wall speed plus the initial noise, up to a margin
// for the lattice's overshoot) and no mass is lost; otherwise the watchdog stops the run
// naming the fluid and the likely cause.
#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include "solver/fluid/fluid_effect.hpp"
#include "solver/scene/warnings.hpp"
#include "tests/stability/stability_support.hpp"

namespace cytosol::stability {
namespace {

constexpr int kSide = 8, kHeight = 16;
constexpr double kNoiseMach = 0.02;

struct Channel {
  Scene scene;
  Fluid* fluid = nullptr;
};

// Periodic in x and y, walls at z = 0 (at rest) and z = H moving along x at Mach `mach`.
std::unique_ptr<Channel> couette_start(double tau, double mach, Collision collision) {
  auto c = std::make_unique<Channel>();
  FluidParams p;
  p.n = {kSide, kSide, kHeight};
  p.tau = tau;
  p.collision = collision;
  p.walls[2].present = true;
  p.walls[2].u_high = Vec3(mach / std::sqrt(3.0), 0, 0);
  c->scene.world.dt_us = 1.0;
  c->scene.world.domain.length_um = Vec3(kSide, kSide, kHeight);
  c->scene.world.domain.periodic = {true, true, false};
  c->fluid = &c->scene.add(std::make_unique<FluidEffect>(make_fluid(p))).fluid();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double noise = kNoiseMach / std::sqrt(3.0) / std::sqrt(3.0);  // per component
  for (int k = 0; k < kHeight; ++k)
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i)
        c->fluid->initialise_node(i, j, k, 1.0, noise * Vec3(u(rng), u(rng), u(rng)));
  return c;
}

// Largest |u| over the channel.
double max_speed(const Fluid& f) {
  double u = 0;
  for (int k = 0; k < kHeight; ++k)
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) u = std::max(u, f.velocity(i, j, k).norm());
  return u;
}

struct Limit {
  double tau, mach;
  Collision collision;
};

class FluidLimits : public ::testing::TestWithParam<Limit> {};

TEST_P(FluidLimits, StaysBoundedOrStopsNamingTheFluid) {
  const Limit l = GetParam();
  auto c = couette_start(l.tau, l.mach, l.collision);
  const double u_wall = l.mach / std::sqrt(3.0), m0 = c->fluid->total_mass();
  c->scene.check_time_step();
  const Outcome o = run_guarded(c->scene, 3000);
  std::ostringstream what;
  what << "fluid tau " << l.tau << " Mach " << l.mach
       << (l.collision == Collision::bgk ? " bgk" : " trt");
  record(what.str(), o);
  if (o.unstable) {
    expect_clear_message(o, "fluid", "likely cause");
    return;
  }
  // Bounded: 10% above the wall speed and the initial noise allows the overshoot of a
  // barely damped lattice (tau near 1/2); a growing mode passes it long before 3000 steps.
  EXPECT_LE(max_speed(*c->fluid), 1.1 * (u_wall + kNoiseMach / std::sqrt(3.0)));
  EXPECT_NEAR(c->fluid->total_mass(), m0, 1e-10 * m0);
}

std::vector<Limit> limits() {
  std::vector<Limit> all;
  for (double tau : {0.5001, 0.501, 0.51, 0.6, 1.0, 3.0})
    for (double mach : {0.05, 0.1, 0.2, 0.3})
      for (Collision c : {Collision::bgk, Collision::trt}) all.push_back({tau, mach, c});
  return all;
}

INSTANTIATE_TEST_SUITE_P(TauAndMach, FluidLimits, ::testing::ValuesIn(limits()));

TEST(MachWarning, ComesAboveOneTenthWhereTheBuildKnowsTheVelocity) {
  EXPECT_EQ(couette_start(0.68, 0.1, Collision::trt)->scene.check_time_step().size(), 0u);
  const auto warnings = couette_start(0.68, 0.3, Collision::trt)->scene.check_time_step();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("Mach 0.3"), std::string::npos) << warnings[0];
  EXPECT_EQ(mach_warning(0.1 / std::sqrt(3.0) * 0.999, "u"), "");
  EXPECT_NE(mach_warning(0.1 / std::sqrt(3.0) * 1.001, "u"), "");
}

}  // namespace
}  // namespace cytosol::stability
