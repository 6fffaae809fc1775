// The `confinement` effect: which DPs feel which cells, leaks, the watchdog, the time-step
// bound, bad input, and DPs fired at a held membrane in the scene's step loop.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "solver/confinement/confinement_effect.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "solver/scene/scene.hpp"
#include "tests/confinement/confinement_test_support.hpp"

namespace cytosol::confinement {
namespace {

using namespace testing_support;

// Two 2.5 um spheres whose membranes pass 0.2 um apart (< c*), 300 DPs inside each.
struct TwoCells : testing::Test {
  Mesh sphere = make_sphere(2.5, 642);
  const Vec3 centres[2] = {Vec3(5.0, 5.0, 5.0), Vec3(10.2, 5.0, 5.0)};
  World world;
  TwoCells() {
    world.domain = Domain{Vec3::Constant(20.0), {true, true, true}};
    std::vector<Vec3> dps, nodes;
    for (const Vec3& c : centres) {
      for (const Vec3& p : in_ball(300, c, 2.4, 1)) dps.push_back(p);
      for (const Vec3& x : sphere.nodes) nodes.push_back(x + c);
    }
    world.points.push_back(point_set(dps, "dps"));
    world.points.push_back(point_set(nodes, "cells"));
  }
  std::span<const Vec3> cell_nodes(int c) const {
    return std::span<const Vec3>(world.points[1].x)
        .subspan(c * sphere.nodes.size(), sphere.nodes.size());
  }
  ConfinementEffect effect(const ConfinementParams& p) { return {0, 1, sphere, 2, p}; }
};

TEST_F(TwoCells, InnerDpsFeelTheirOwnCellOnly) {
  ConfinementEffect e = effect(inner_confinement(0.2));
  e.add_forces(world);
  const particles::SoftSphere force = inner_confinement(0.2).force();
  const auto& dps = world.points[0];
  std::size_t contacts = 0;
  for (std::size_t i = 0; i < dps.size(); ++i) {
    Vec3 expected = Vec3::Zero();
    for (const Vec3& y : cell_nodes(static_cast<int>(i / 300))) {
      const Vec3 r = dps.x[i] - y;
      contacts += r.norm() < 0.4 ? 1 : 0;
      expected += force.force_nN(r.norm()) * r.normalized();
    }
    ASSERT_LT((dps.f[i] - expected).norm(), 1e-12 * (1.0 + expected.norm())) << i;
  }
  EXPECT_EQ(e.last_contacts().count, contacts);
  EXPECT_GT(contacts, 100u);
  EXPECT_LT((net(dps.f) + net(world.points[1].f)).norm(), 1e-12 * contacts);
}

TEST_F(TwoCells, OuterDpsFeelEveryCell) {
  std::vector<Vec3> around;  // between the cells and outside them
  for (const Vec3& p : in_ball(3000, Vec3(7.6, 5.0, 5.0), 5.0, 2))
    if ((p - centres[0]).norm() > 2.6 && (p - centres[1]).norm() > 2.6) around.push_back(p);
  world.points[0] = point_set(around, "suspension");
  const ConfinementParams outer = outer_confinement(0.5);  // c* = 0.625 um
  ConfinementEffect e = effect(outer);
  e.add_forces(world);
  const particles::SoftSphere force = outer.force();
  for (std::size_t i = 0; i < around.size(); ++i) {
    Vec3 expected = Vec3::Zero();
    for (const Vec3& y : world.points[1].x) {
      const Vec3 r = around[i] - y;
      expected += force.force_nN(r.norm()) * r.normalized();
    }
    ASSERT_LT((world.points[0].f[i] - expected).norm(), 1e-12 * (1.0 + expected.norm())) << i;
  }
  EXPECT_EQ(e.leaks(world), 0u);
  world.points[0].x[0] = centres[1];
  EXPECT_EQ(e.leaks(world), 1u);
}

TEST_F(TwoCells, CountsInnerDpsOutsideTheirCell) {
  ConfinementEffect e = effect(inner_confinement(0.2));
  EXPECT_EQ(e.leaks(world), 0u);
  world.points[0].x[3] = centres[1];                   // in the other cell
  world.points[0].x[4] = Vec3(7.6, 5.0, 5.0);          // between the two
  world.points[0].x[5] = centres[0] + Vec3(20, 0, 0);  // its own cell, one box over
  EXPECT_EQ(e.leaks(world), 2u);
}

TEST_F(TwoCells, WatchdogNamesPiercingContactsAndLeaks) {
  ConfinementEffect e = effect(inner_confinement(0.2));
  e.add_forces(world);
  EXPECT_EQ(e.health(world), "");
  const Vec3 node = cell_nodes(0)[7];
  world.points[0].x[0] = node - 0.01 * (node - centres[0]).normalized();  // just inside
  world.points[0].x[1] = centres[1];
  e.add_forces(world);
  const std::string why = e.health(world);
  EXPECT_NE(why.find("1 DP-membrane contacts closer than 0.25 c* = 0.1 um"), std::string::npos)
      << why;
  EXPECT_NE(why.find("1 DPs outside their cell"), std::string::npos) << why;
}

TEST_F(TwoCells, ALeakNamesTheHoleADeformedMembraneOpened) {
  ConfinementEffect e = effect(inner_confinement(0.2));  // c* = 0.4 um
  world.points[0].x[0] = centres[1];
  const std::string at_rest = e.health(world);
  EXPECT_NE(at_rest.find("1 DPs outside their cell (the membrane's largest force-free hole now"),
            std::string::npos)
      << at_rest;
  EXPECT_EQ(at_rest.find("no longer closes"), std::string::npos) << at_rest;
  // Cell 1 stretched 2.5x along x: its triangles' gaps pass c*.
  for (std::size_t k = sphere.nodes.size(); k < world.points[1].size(); ++k)
    world.points[1].x[k][0] = centres[1][0] + 2.5 * (world.points[1].x[k][0] - centres[1][0]);
  const std::string stretched = e.health(world);
  EXPECT_NE(stretched.find("of cell 1, against c* = 0.4 um"), std::string::npos) << stretched;
  EXPECT_NE(stretched.find("the deformed membrane has a hole c* no longer closes"),
            std::string::npos)
      << stretched;
}

TEST_F(TwoCells, TimeStepBoundFollowsTheContactStiffness) {
  ConfinementEffect e = effect(inner_confinement(0.2));
  const double k = inner_confinement(0.2).force().stiffness_nN_per_um(0.36);  // at 0.9 c*
  const double bound = e.dt_bound_us(world);
  // z contacts: 2 sqrt(m / (2 z k)) with m = 1 pg; z >= 1.
  const double z = 2.0 / (bound * bound) / k;
  EXPECT_GE(z, 1.0 - 1e-9);
  EXPECT_NEAR(z, std::round(z), 1e-9);
  EXPECT_GT(bound, 0.05);  // the paper's dt
  world.points[0].mass_pg = 0.25;
  EXPECT_NEAR(e.dt_bound_us(world), 0.5 * bound, 1e-12);
}

TEST_F(TwoCells, RefusesWhatItCannotActOn) {
  EXPECT_THROW(effect(inner_confinement(0.1)), std::invalid_argument);  // c* = 0.2: holes
  EXPECT_THROW(ConfinementEffect(1, 1, sphere, 2, inner_confinement(0.2)), std::invalid_argument);
  ConfinementEffect e = effect(inner_confinement(0.2));
  world.points[0].resize(599);  // does not split into two cells
  EXPECT_THROW(e.add_forces(world), std::invalid_argument);
  world.points[1].resize(642);  // one cell's nodes for two cells
  EXPECT_THROW(e.dt_bound_us(world), std::invalid_argument);
  EXPECT_THROW(ConfinementEffect(0, 2, sphere, 2, inner_confinement(0.2)).leaks(world),
               std::invalid_argument);
}

TEST(Confinement, DpsFiredAtAHeldMembraneStayInside) {
  Scene scene;
  const Mesh sphere = make_sphere(2.5, 642);
  scene.world.domain = Domain{Vec3::Constant(10.0), {false, false, false}};
  std::vector<Vec3> dps = in_ball(200, Vec3::Constant(5.0), 2.0, 4);
  std::vector<Vec3> nodes;
  for (const Vec3& x : sphere.nodes) nodes.push_back(x + Vec3::Constant(5.0));
  scene.world.points.push_back(point_set(dps, "dps"));
  scene.world.points.push_back(point_set(nodes, "cell"));
  scene.world.points[1].fixed.assign(nodes.size(), 1);
  for (std::size_t i = 0; i < dps.size(); ++i)  // 0.1 um/us outwards
    scene.world.points[0].v[i] = 0.1 * (dps[i] - Vec3::Constant(5.0)).normalized();
  auto& e = scene.add(std::make_unique<ConfinementEffect>(0, 1, sphere, 1, inner_confinement(0.2)));
  scene.check_time_step();
  scene.run(2000);  // 10 um of flight each: several bounces
  EXPECT_EQ(e.leaks(scene.world), 0u);
  EXPECT_EQ(e.health(scene.world), "");
  EXPECT_GT(scene.cost_by_effect_s().at("confinement"), 0.0);
}

}  // namespace
}  // namespace cytosol::confinement
