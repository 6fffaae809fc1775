#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "solver/coupling/friction_coupling.hpp"
#include "solver/fluid/fluid_effect.hpp"
#include "solver/scene/scene.hpp"

using namespace cytosol;

namespace {
struct CoupledBox {
  Scene scene;
  Fluid* fluid = nullptr;
  LatticeUnits units{1.0, 0.05, 1.0};

  CoupledBox(int n, std::array<bool, 3> walls, std::size_t points, double gamma, unsigned seed,
             bool implicit = false) {
    FluidParams fp;
    fp.n = {n, n, n};
    fp.tau = units.tau(1.2);
    for (int k = 0; k < 3; ++k) fp.walls[k].present = walls[k];
    scene.world.dt_us = units.dt_us;
    scene.world.domain.length_um = Vec3::Constant(n);
    for (int k = 0; k < 3; ++k) scene.world.domain.periodic[k] = !walls[k];
    PointSet p;
    p.name = "points";
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> pos(0.3, n - 0.3), vel(-0.01, 0.01);
    for (std::size_t i = 0; i < points; ++i) {
      p.x.emplace_back(pos(rng), pos(rng), pos(rng));
      p.v.emplace_back(vel(rng), vel(rng), vel(rng));
    }
    p.f.assign(points, Vec3::Zero());
    scene.world.points.push_back(p);
    fluid = &scene.add(std::make_unique<FluidEffect>(make_fluid(fp))).fluid();
    scene.add(std::make_unique<FrictionCoupling>(*fluid, units)).couple(0, gamma, implicit);
  }
  // Physical momentum (pg um/us) of fluid plus points.
  Vec3 momentum() const {
    Vec3 P = fluid->total_momentum() * units.mass_pg() * units.agrid_um / units.dt_us;
    for (const auto& v : scene.world.points[0].v) P += scene.world.points[0].mass_pg * v;
    return P;
  }
  double point_kinetic_energy() const {
    double e = 0;
    for (const auto& v : scene.world.points[0].v) e += 0.5 * v.squaredNorm();
    return e;
  }
};
}  // namespace

TEST(FrictionCoupling, ConservesTotalMomentumInAPeriodicBox) {
  CoupledBox box(8, {false, false, false}, 300, 1.0, 7);
  const Vec3 P0 = box.momentum();
  box.scene.run(200);
  const Vec3 P1 = box.momentum();
  EXPECT_LT((P1 - P0).norm(), 1e-10 * (1.0 + P0.norm()))
      << P0.transpose() << " -> " << P1.transpose();
}

TEST(FrictionCoupling, PointsAtRestInAFluidAtRestStayAtRest) {
  CoupledBox box(6, {true, true, true}, 50, 1.0, 3);
  for (auto& v : box.scene.world.points[0].v) v.setZero();
  const auto x0 = box.scene.world.points[0].x;
  box.scene.run(100);
  for (std::size_t i = 0; i < x0.size(); ++i) EXPECT_EQ(box.scene.world.points[0].x[i], x0[i]);
}

TEST(FrictionCoupling, DissipatesAndStaysBoundedNearWallsAndInDenseSets) {
  // A dense set (about 2 points per node) close to the walls: the coupling must
  // damp relative motion, never amplify it.
  CoupledBox box(6, {false, false, true}, 450, 1.0, 11);
  const double e0 = box.point_kinetic_energy();
  box.scene.run(400);
  EXPECT_NO_THROW(box.scene.check_health());
  EXPECT_LT(box.point_kinetic_energy(), e0);
}

TEST(FrictionCoupling, RelaxesAPointToTheFluidVelocity) {
  CoupledBox box(8, {false, false, false}, 1, 1.0, 5);
  box.fluid->initialise(1.0, Vec3(box.units.velocity_to_lattice(0.01), 0, 0));
  box.scene.world.points[0].v[0].setZero();
  box.scene.run(400);
  // One point barely disturbs 512 nodes: it ends at the common velocity.
  const double u_common = 0.01 * 512.0 / (512.0 + 1.0);
  EXPECT_NEAR(box.scene.world.points[0].v[0].x(), u_common, 1e-4 * 0.01);
}

TEST(FrictionCoupling, RefusesATimeStepPastItsBound) {
  CoupledBox box(4, {false, false, false}, 1, 100.0, 1);  // gamma dt / m = 5
  EXPECT_THROW(box.scene.check_time_step(), std::invalid_argument);
}

TEST(FrictionCoupling, RefusesADenseSetWhoseFluidNodesOvershoot) {
  // 15 points per node (DPs of r_h = 0.2 um at phi = 0.5), each within its own bound
  // (gamma dt / m = 0.23) but loading a node with 15 gamma dt / (rho a^3) = 3.4.
  CoupledBox dense(4, {false, false, false}, 15 * 64, 4.52, 2);
  EXPECT_THROW(dense.scene.check_time_step(), std::invalid_argument);
  const double e0 = dense.point_kinetic_energy();
  EXPECT_THROW(
      {
        dense.scene.run(400);
        dense.scene.check_health();
        if (!(dense.point_kinetic_energy() < e0)) throw std::runtime_error("energy grew");
      },
      std::exception);
  CoupledBox weak(4, {false, false, false}, 15 * 64, 0.5, 2);  // 15 gamma dt / (rho a^3) = 0.38
  EXPECT_NO_THROW(weak.scene.check_time_step());
  weak.scene.run(400);
  EXPECT_LT(weak.point_kinetic_energy(), e0);
}

TEST(FrictionCoupling, TheImplicitExchangeHoldsTheDenseSetTheExplicitOneCannot) {
  // The set above at Stokes' friction for r_h = 0.2 um: no bound to refuse, damped, and
  // the momentum exchange still exact.
  CoupledBox dense(4, {false, false, false}, 15 * 64, 4.52, 2, true);
  EXPECT_NO_THROW(dense.scene.check_time_step());
  const double e0 = dense.point_kinetic_energy();
  const Vec3 P0 = dense.momentum();
  dense.scene.run(400);
  EXPECT_NO_THROW(dense.scene.check_health());
  EXPECT_LT(dense.point_kinetic_energy(), 1e-3 * e0);
  EXPECT_LT((dense.momentum() - P0).norm(), 1e-10 * (1.0 + P0.norm()));
}

TEST(FrictionCoupling, TheImplicitExchangeOfASparseSetIsNearlyTheExplicitOne) {
  // One point per 8 nodes at gamma dt / m = 0.05: lambda is small, gamma_eff within a few
  // percent of gamma, and both relax a point to the fluid alike.
  CoupledBox a(8, {false, false, false}, 64, 1.0, 9), b(8, {false, false, false}, 64, 1.0, 9, true);
  a.scene.run(20), b.scene.run(20);
  const auto& va = a.scene.world.points[0].v;
  const auto& vb = b.scene.world.points[0].v;
  for (std::size_t i = 0; i < va.size(); ++i) EXPECT_NEAR(vb[i].x(), va[i].x(), 0.05 * 0.01);
}

TEST(FrictionCoupling, ExchangesTheSameOnOneThreadAndOnTwo) {
  // Enough points to locate, sort and exchange on the threads, against walls in z (an odd
  // slab count wraps in x and y only): the points and the flow agree bit for bit.
  for (bool implicit : {false, true}) {
    std::vector<std::unique_ptr<CoupledBox>> runs;
    const int threads = omp_get_max_threads();
    for (int t : {1, 2}) {
      omp_set_num_threads(t);
      runs.push_back(std::make_unique<CoupledBox>(19, std::array<bool, 3>{false, false, true}, 8000,
                                                  1.0, 4, implicit));
      runs.back()->scene.run(5);
    }
    omp_set_num_threads(threads);
    const PointSet &a = runs[0]->scene.world.points[0], &b = runs[1]->scene.world.points[0];
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.x[i], b.x[i]) << "implicit " << implicit << " point " << i;
      ASSERT_EQ(a.v[i], b.v[i]) << "implicit " << implicit << " point " << i;
    }
    for (int k = 0; k < 19; ++k)
      for (int j = 0; j < 19; ++j)
        for (int i = 0; i < 19; ++i)
          ASSERT_EQ(runs[0]->fluid->velocity(i, j, k), runs[1]->fluid->velocity(i, j, k));
  }
}
