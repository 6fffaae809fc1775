// The `membrane` effect: many cells in one point set, the time step bound, the
// watchdog, and a short run through the scene's step loop.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "solver/membrane/cell_points.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/scene/scene.hpp"
#include "tests/membrane/membrane_test_support.hpp"

namespace cytosol {
namespace {

using namespace testing_support;

const Vec3 kCentres[] = {{10, 10, 10}, {20, 10, 10}, {10, 25, 10}};

struct ThreeCells : testing::Test {
  Mesh rbc = make_rbc();
  World world;
  std::unique_ptr<MembraneEffect> effect;
  ThreeCells() {
    world.points.push_back(make_cell_points(rbc, kCentres, "rbc"));
    effect = std::make_unique<MembraneEffect>(MembraneModel(rbc, paper_rbc_params()), 0, 3);
  }
  std::span<Vec3> cell(int c) { return std::span(world.points[0].x).subspan(c * 1002, 1002); }
};

TEST_F(ThreeCells, PlacesEachCellAtItsCentre) {
  ASSERT_EQ(world.points[0].size(), 3u * 1002u);
  for (int c = 0; c < 3; ++c)
    EXPECT_LT((node_centroid(effect->cell_positions(world, c)) - kCentres[c]).norm(), 1e-12);
}

TEST_F(ThreeCells, GivesEachCellTheForceOfItsOwnModel) {
  auto& x = world.points[0].x;
  x = perturbed(x, 0.05, 1);
  effect->add_forces(world);
  for (int c = 0; c < 3; ++c) {
    const auto mine = cell(c);
    const auto expected = forces(effect->model(), mine, std::vector<Vec3>(1002, Vec3::Zero()));
    for (int i = 0; i < 1002; ++i)
      ASSERT_LT((world.points[0].f[c * 1002 + i] - expected[i]).norm(), 1e-14);
  }
}

TEST_F(ThreeCells, RefusesAPointSetOfTheWrongSize) {
  world.points[0].resize(1002);
  EXPECT_THROW(effect->add_forces(world), std::invalid_argument);
  EXPECT_THROW(MembraneEffect(effect->model(), 3, 1).add_forces(world), std::invalid_argument);
}

TEST_F(ThreeCells, RefusesACellOutOfRange) {
  EXPECT_THROW(effect->cell_positions(world, 3), std::out_of_range);
  EXPECT_THROW(effect->cell_positions(world, -1), std::out_of_range);
}

TEST_F(ThreeCells, IsHealthyAtRest) { EXPECT_EQ(effect->health(world), ""); }

TEST_F(ThreeCells, ReportsANonFinitePositionByCell) {
  cell(2)[17].x() = std::nan("");
  EXPECT_EQ(effect->health(world), "non-finite position of node 17 in cell 2");
}

TEST_F(ThreeCells, ReportsAnOverstretchedEdgeByCell) {
  cell(1)[5] += Vec3(3.0, 0.0, 0.0);
  const std::string why = effect->health(world);
  EXPECT_NE(why.find("lambda = "), std::string::npos) << why;
  EXPECT_NE(why.find("above 3"), std::string::npos) << why;
  EXPECT_NE(why.find("in cell 1"), std::string::npos) << why;
}

TEST_F(ThreeCells, ReportsAnInvertedTriangleByCell) {
  // Push a node just across the opposite edge of one of its triangles, in the
  // tangent plane: that triangle flips, its neighbours do not.
  const Triangle t = rbc.triangles[700];
  auto x = cell(0);
  const Vec3 mid = 0.5 * (x[t[1]] + x[t[2]]);
  x[t[0]] = mid + 0.3 * (mid - x[t[0]]);
  EXPECT_GE(effect->model().diagnostics(x).inverted_triangles, 1);
  EXPECT_LT(effect->model().diagnostics(x).max_edge_ratio, 3.0);
  const std::string why = effect->health(world);
  EXPECT_NE(why.find("inverted triangles = "), std::string::npos) << why;
  EXPECT_NE(why.find("in cell 0"), std::string::npos) << why;
}

TEST(Diagnostics, AStronglyStretchedCellHasNoInvertedTriangles) {
  const Mesh rbc = make_rbc();
  const MembraneModel model(rbc, paper_rbc_params());
  std::vector<Vec3> x;
  for (const Vec3& p : rbc.nodes) x.push_back(Vec3(1.8 * p.x(), 0.6 * p.y(), 0.8 * p.z()));
  const MembraneDiagnostics d = model.diagnostics(x);
  EXPECT_EQ(d.inverted_triangles, 0);
  EXPECT_GT(d.max_edge_ratio, 1.5);
  EXPECT_LT(d.min_edge_ratio, 0.9);
}

TEST(TimeStepBound, FollowsTheStiffnessBoundAndThePointMass) {
  const Mesh sphere = make_sphere(3.0, 304);
  World world;
  world.points.push_back(make_cell_points(sphere, std::vector<Vec3>{{0, 0, 0}}, "sphere", 4.0));
  const MembraneEffect effect(MembraneModel(sphere, paper_sphere_params()), 0, 1);
  const double k = effect.model().stiffness().stiffness_nN_um;
  EXPECT_GT(k, 12.0 * 2.0);  // at least the stretching springs at each node
  EXPECT_DOUBLE_EQ(effect.dt_bound_us(world), 2.0 * std::sqrt(4.0 / k));
  MembraneParams viscous = paper_sphere_params();
  viscous.k_visc = 1000.0;  // damping now the stiffest
  const MembraneEffect damped(MembraneModel(sphere, viscous), 0, 1);
  EXPECT_DOUBLE_EQ(damped.dt_bound_us(world),
                   2.0 * 4.0 / damped.model().stiffness().damping_nN_us_um);
}

// A perturbed cell integrated without damping by the scene's velocity Verlet:
// below the bound the energy stays bounded, far above it the cell blows up.
double energy_after(double dt_over_bound, int steps) {
  const Mesh sphere = make_sphere(3.0, 162);
  Scene scene;
  scene.world.points.push_back(make_cell_points(sphere, std::vector<Vec3>{{0, 0, 0}}, "cell"));
  auto& effect = scene.add(
      std::make_unique<MembraneEffect>(MembraneModel(sphere, paper_sphere_params()), 0, 1));
  scene.world.dt_us = dt_over_bound * effect.dt_bound_us(scene.world);
  scene.step_past_bound = true;  // the test steps past the bound on purpose, to see it blow up
  auto& x = scene.world.points[0].x;
  x = perturbed(x, 0.02, 8);
  scene.watch_every = 0;
  for (int i = 0; i < steps && x[0].allFinite() && x[0].norm() < 1e3; ++i) scene.step();
  return effect.model().energy(x);
}

TEST(TimeStepBound, SeparatesStableFromUnstable) {
  const double e0 = energy_after(0.0, 0);
  EXPECT_LT(energy_after(0.95, 1000), 2.0 * e0);
  const double blown = energy_after(8.0, 1000);
  EXPECT_TRUE(!std::isfinite(blown) || blown > 1e3 * e0) << blown;
}

TEST(Scene, ARelaxingViscousRbcLosesEnergyAndStaysHealthy) {
  const Mesh rbc = make_rbc();
  MembraneParams p = paper_rbc_params();
  p.k_visc = 0.2;
  Scene scene;
  scene.world.dt_us = 0.05;
  scene.world.points.push_back(make_cell_points(rbc, std::vector<Vec3>{{5, 5, 5}}, "rbc"));
  auto& effect = scene.add(std::make_unique<MembraneEffect>(MembraneModel(rbc, p), 0, 1));
  scene.check_time_step();
  auto& x = scene.world.points[0].x;
  x = perturbed(x, 0.05, 2);
  const double e0 = effect.model().energy(x);
  scene.run(200);
  EXPECT_LT(effect.model().energy(x), 0.5 * e0);
  EXPECT_EQ(scene.effect_names(), std::vector<std::string>{"membrane"});
}

}  // namespace
}  // namespace cytosol
