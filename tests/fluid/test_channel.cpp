// Steady channel flows between halfway bounce-back walls against their analytic profiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/fluid/fluid_cases.hpp"

namespace {

using namespace cytosol;
using test::centre;
using test::channel;
using test::viscosity;

constexpr int height = 10;

// Relative L-infinity distance between the plane-mean flow along `flow_axis` and
// `exact`, after enough steps for the slowest shear mode to decay by e^-25.
template <class Profile>
double steady_profile_error(std::unique_ptr<Fluid>& fluid, int wall_axis, int flow_axis,
                            Profile exact) {
  const double nu = viscosity(fluid->params().tau);
  const int steps = static_cast<int>(25.0 * height * height / (M_PI * M_PI * nu)) + 50;
  for (int s = 0; s < steps; ++s) fluid->step();
  EXPECT_EQ(fluid->health(), "");
  double err = 0, scale = 0;
  for (int k = 0; k < height; ++k) {
    const double u = fluid->mean_velocity(wall_axis, k)[flow_axis];
    err = std::max(err, std::abs(u - exact(centre(k))));
    scale = std::max(scale, std::abs(exact(centre(k))));
  }
  return err / scale;
}

// Poiseuille flow driven by a body force g between walls at 0 and H. With halfway
// bounce-back the lattice solution is the parabola plus a uniform slip set by the
// magic parameter Lambda of the collision (BGK: Lambda = (tau - 1/2)^2):
//   u(z) = g / (2 nu) [z (H - z) + (4 Lambda - 3/4) / 3],
// which vanishes at Lambda = 3/16. `with_slip` compares against that form,
// otherwise against the bare parabola.
double poiseuille_error(int wall_axis, FluidParams p, bool with_slip = false) {
  const int flow_axis = (wall_axis + 1) % 3;
  auto fluid = make_fluid(p);
  const double g = 1e-5;
  Vec3 force = Vec3::Zero();
  force[flow_axis] = g;
  fluid->set_body_force(force);
  const double nu = viscosity(p.tau);
  const double lambda = p.collision == Collision::bgk ? (p.tau - 0.5) * (p.tau - 0.5) : p.magic;
  const double slip = with_slip ? (4 * lambda - 0.75) / 3 : 0.0;
  return steady_profile_error(fluid, wall_axis, flow_axis,
                              [&](double z) { return g / (2 * nu) * (z * (height - z) + slip); });
}

double poiseuille_error(int wall_axis, double tau, Collision collision, bool with_slip = false) {
  return poiseuille_error(wall_axis, channel(wall_axis, height, 3, tau, collision), with_slip);
}

TEST(Poiseuille, TrtPutsTheWallHalfWayAtAnyTau) {
  for (double tau : {0.6, 1.0, 2.0})
    EXPECT_LT(poiseuille_error(2, tau, Collision::trt), 1e-10) << tau;
}

TEST(Poiseuille, TrtIsExactForWallsOnEveryAxis) {
  for (int axis : {0, 1}) EXPECT_LT(poiseuille_error(axis, 0.8, Collision::trt), 1e-10) << axis;
}

TEST(Poiseuille, BgkErrorIsTheTauDependentSlipAndTrtBeatsIt) {
  const double at_08 = poiseuille_error(2, 0.8, Collision::bgk);
  EXPECT_LT(at_08, 1e-2);
  EXPECT_LT(poiseuille_error(2, 0.8, Collision::bgk, true), 1e-10);
  const double bgk_2 = poiseuille_error(2, 2.0, Collision::bgk);
  EXPECT_GT(bgk_2, 0.05);
  EXPECT_LT(poiseuille_error(2, 2.0, Collision::trt), 1e-6 * bgk_2);
}

TEST(Poiseuille, TrtSlipFollowsTheMagicParameter) {
  FluidParams p = channel(2, height, 3, 1.0, Collision::trt);
  p.magic = 0.25;
  EXPECT_GT(poiseuille_error(2, p), 1e-3);
  EXPECT_LT(poiseuille_error(2, p, true), 1e-10);
}

// Couette flow between walls moving at u_low and u_high: a linear profile.
double couette_error(int wall_axis, double u_low, double u_high, Collision collision) {
  const int flow_axis = (wall_axis + 2) % 3;
  FluidParams p = channel(wall_axis, height, 2, 0.9, collision);
  p.walls[wall_axis].u_low[flow_axis] = u_low;
  p.walls[wall_axis].u_high[flow_axis] = u_high;
  auto fluid = make_fluid(p);
  return steady_profile_error(fluid, wall_axis, flow_axis,
                              [&](double z) { return u_low + (u_high - u_low) * z / height; });
}

TEST(Couette, MovingTopWallDragsALinearProfile) {
  for (int axis : {0, 1, 2})
    EXPECT_LT(couette_error(axis, 0.0, 0.01, Collision::trt), 1e-10) << axis;
  EXPECT_LT(couette_error(2, 0.0, 0.01, Collision::bgk), 1e-10);
}

TEST(Couette, MirroredWallsShearAboutTheMidplane) {
  EXPECT_LT(couette_error(2, -0.005, 0.005, Collision::trt), 1e-10);
}

}  // namespace
