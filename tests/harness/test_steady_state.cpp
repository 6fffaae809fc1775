#include <gtest/gtest.h>

#include <cmath>

#include "harness/measure/steady_state.hpp"

using namespace cytosol;
using namespace cytosol::harness;

namespace {

// A stretch like the jammed cell's (rbc_stretching's notes): a fast approach (tau 2 ms)
// and a creep of 2 um with tau 30 ms that comes in bursts, once per ms, as jammed DPs
// rearrange; probed every 0.1 ms. The scene has no effects: only its clock runs.
double d_a_um(const Scene& scene) {
  const double t_ms = scene.world.time_us() * 1e-3;
  return 12.0 - 4.0 * std::exp(-t_ms / 2.0) - 2.0 * std::exp(-std::floor(t_ms) / 30.0);
}

SteadyState stretch(Scene& scene, double halfway_tol) {
  scene.world.dt_us = 0.05;
  Progress quiet({}, false);
  const SteadyCriterion c{2000, 1e-4, halfway_tol, 20000, 4000000};
  return run_to_steady(
      scene, [&] { return d_a_um(scene); }, c, quiet);
}

}  // namespace

TEST(SteadyState, ThePerProbeTestAloneStopsInTheCreep) {
  Scene scene;
  const SteadyState s = stretch(scene, 0.0);
  ASSERT_TRUE(s.converged);
  // The first probe between two bursts once the fast part is done (~10 ms), with most
  // of the creep still to come.
  EXPECT_LT(s.steps * 0.05e-3, 15.0);
  EXPECT_GT(12.0 - d_a_um(scene), 1.0);
}

TEST(SteadyState, TheHalfwayTestWaitsForTheCreep) {
  Scene scene;
  const SteadyState s = stretch(scene, 0.02);
  ASSERT_TRUE(s.converged);
  EXPECT_LE(s.halfway_rel, 0.02);
  EXPECT_LE(s.change_rel, 1e-4);
  // 2 (e^(-t/60) - e^(-t/30)) <= 0.02 d from t = 118 ms (3.9 tau of the creep), 0.04 um
  // short of the end. Before the creep shows (t << 30 ms) the test is as blind as the
  // per-probe one: min_steps must cover the fast part, as it does here.
  EXPECT_GT(s.steps * 0.05e-3, 110.0);
  EXPECT_LT(12.0 - d_a_um(scene), 0.06);
}

TEST(SteadyState, StopsAtMaxStepsUnconverged) {
  Scene scene;
  scene.world.dt_us = 0.05;
  Progress quiet({}, false);
  const SteadyCriterion c{2000, 1e-4, 0.01, 20000, 100000};
  const SteadyState s = run_to_steady(
      scene, [&] { return d_a_um(scene); }, c, quiet);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.steps, 100000);
}
