// A time step at and past each effect's stability bound is refused when the scene is built,
// with the bound in the message; just below it the scene is accepted. For the membrane the
// bound is also shown to separate runs that stay bounded from runs the watchdog stops.
#include <cmath>
#include <functional>
#include <memory>
#include <sstream>

#include "solver/confinement/confinement_effect.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/fluid/fluid_effect.hpp"
#include "solver/membrane/cell_points.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "solver/particles/particle_effect.hpp"
#include "solver/particles/seeding.hpp"
#include "tests/stability/stability_support.hpp"

namespace cytosol::stability {
namespace {

constexpr double kBox_um = 10.0;

void periodic_box(Scene& s) {
  s.world.domain.length_um = Vec3::Constant(kBox_um);
  s.world.domain.periodic = {true, true, true};
}

// An RBC at the box centre (Table A2 moduli, light nodes so the bound is tight). Some
// membrane viscosity stands in for the fluid: undamped, the non-gradient area terms can
// grow slowly at any dt (solver/membrane/stiffness_bound.hpp).
void add_rbc(Scene& s) {
  const Mesh rbc = make_rbc(400);
  const Vec3 centre[] = {Vec3::Constant(0.5 * kBox_um)};
  s.world.points.push_back(make_cell_points(rbc, centre, "rbc", 0.01));
  MembraneParams p = paper_rbc_params();
  p.k_visc = 0.002;
  s.add(std::make_unique<MembraneEffect>(MembraneModel(rbc, p), s.world.points.size() - 1, 1));
}

std::unique_ptr<Scene> membrane_scene() {
  auto s = std::make_unique<Scene>();
  periodic_box(*s);
  add_rbc(*s);
  return s;
}

std::unique_ptr<Scene> particle_scene() {
  auto s = std::make_unique<Scene>();
  Domain box;
  box.length_um = Vec3::Constant(2.0);
  s->world.domain = box;
  const std::size_t n = particles::particle_count(0.3, 8.0, 0.2);
  s->world.points.push_back(resting_points("dps", particles::seed_uniform(box, n, 7), 0.01));
  s->add(std::make_unique<particles::ParticleEffect>(
      0, particles::paper_particles(0.2, 10.0, "soft_sphere")));
  return s;
}

std::unique_ptr<Scene> confinement_scene() {
  auto s = std::make_unique<Scene>();
  s->world.domain.length_um = Vec3::Constant(kBox_um);
  s->world.domain.periodic = {false, false, false};
  const Mesh sphere = make_sphere(2.5, 642);
  std::vector<Vec3> nodes, dps;
  for (const Vec3& x : sphere.nodes) nodes.push_back(x + Vec3::Constant(5.0));
  for (const Vec3& x : sphere.nodes) dps.push_back(0.85 * x + Vec3::Constant(5.0));  // just inside
  s->world.points.push_back(resting_points("dps", dps, 0.01));
  s->world.points.push_back(resting_points("cell", nodes, 0.01));
  s->add(std::make_unique<confinement::ConfinementEffect>(0, 1, sphere, 1,
                                                          confinement::inner_confinement(0.2)));
  return s;
}

std::unique_ptr<Scene> coupling_scene() {
  auto s = std::make_unique<Scene>();
  periodic_box(*s);
  FluidParams p;
  p.n = {10, 10, 10};
  auto& fluid = s->add(std::make_unique<FluidEffect>(make_fluid(p))).fluid();
  s->world.points.push_back(resting_points("bead", {Vec3::Constant(5.0)}));
  s->add(std::make_unique<FrictionCoupling>(fluid, LatticeUnits(1.0, 0.05, 1.0))).couple(0, 2.0);
  return s;
}

struct Case {
  const char* effect;
  std::function<std::unique_ptr<Scene>()> make;
};

class TimeStepBound : public ::testing::TestWithParam<Case> {};

TEST_P(TimeStepBound, AtAndPastTheBoundIsRefusedWithTheBound) {
  auto s = GetParam().make();
  const Scene::TimeStepBound b = s->dt_bound();
  ASSERT_EQ(b.effect, GetParam().effect);
  ASSERT_GT(b.dt_us, 0.0);
  ASSERT_TRUE(std::isfinite(b.dt_us));
  for (double factor : {1.0, 1.5}) {
    s->world.dt_us = factor * b.dt_us;
    try {
      s->check_time_step();
      ADD_FAILURE() << "dt = " << factor << " x bound accepted";
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(b.effect + ": dt_us", 0), 0u) << m;
      std::ostringstream bound;
      bound << "stability bound " << b.dt_us << " us";
      EXPECT_NE(m.find(bound.str()), std::string::npos) << m;
    }
  }
  s->world.dt_us = std::nextafter(b.dt_us, 0.0);
  EXPECT_NO_THROW(s->check_time_step());
  std::cout << "[hard case] " << b.effect << ": dt bound " << b.dt_us
            << " us, refused at and past it\n";
}

INSTANTIATE_TEST_SUITE_P(EveryEffect, TimeStepBound,
                         ::testing::Values(Case{"membrane", membrane_scene},
                                           Case{"particles", particle_scene},
                                           Case{"confinement", confinement_scene},
                                           Case{"coupling", coupling_scene}),
                         [](const auto& info) { return std::string(info.param.effect); });

// Below the bound a kicked RBC stays bounded; well past it the watchdog stops it and the
// message names the membrane, the stretch and the time step against the bound.
TEST(TimeStepBound, SeparatesABoundedMembraneFromOneTheWatchdogStops) {
  auto kicked = [](double factor) {
    auto s = membrane_scene();
    s->world.dt_us = factor * s->dt_bound().dt_us;
    auto& x = s->world.points[0].x;
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] += 0.02 * Vec3(std::sin(3.0 * i), std::cos(5.0 * i), std::sin(7.0 * i));
    return s;
  };
  auto stable = kicked(0.9);
  const Outcome ok = run_guarded(*stable, 4000);
  record("membrane at 0.9 x dt bound, kicked", ok);
  EXPECT_FALSE(ok.unstable) << ok.message;
  auto fast = kicked(3.0);
  fast->step_past_bound = true;
  const Outcome stopped = run_guarded(*fast, 4000);
  record("membrane at 3 x dt bound, kicked", stopped);
  expect_clear_message(stopped, "membrane", "stability bound");
}

}  // namespace
}  // namespace cytosol::stability
