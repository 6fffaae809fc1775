// Mass and momentum bookkeeping of the sweep, its forcing and its walls.
#include <gtest/gtest.h>

#include <random>

#include "tests/fluid/fluid_cases.hpp"

namespace {

using namespace cytosol;

// Every node at the equilibrium of a random density and velocity.
void perturb(Fluid& fluid, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const auto& n = fluid.params().n;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        fluid.initialise_node(i, j, k, 1.0 + 0.05 * d(rng), Vec3(d(rng), d(rng), d(rng)) * 0.03);
}

FluidParams box(int nx, int ny, int nz, Collision collision = Collision::trt) {
  FluidParams p;
  p.n = {nx, ny, nz};
  p.tau = 0.7;
  p.collision = collision;
  return p;
}

TEST(Conservation, PeriodicBoxKeepsMassAndMomentumToRoundOff) {
  for (Collision collision : {Collision::trt, Collision::bgk}) {
    auto fluid = make_fluid(box(6, 5, 4, collision));
    perturb(*fluid, 1);
    const double mass = fluid->total_mass();
    const Vec3 momentum = fluid->total_momentum();
    ASSERT_GT(momentum.norm(), 1e-3);
    for (int s = 0; s < 51; ++s) fluid->step();  // ends on an even sweep: both kinds ran
    EXPECT_NEAR(fluid->total_mass(), mass, 1e-12 * mass);
    EXPECT_LT((fluid->total_momentum() - momentum).norm(), 1e-13 * fluid->nodes());
    EXPECT_EQ(fluid->health(), "");
  }
}

TEST(Conservation, UniformBodyForceAddsItsImpulseEachStep) {
  auto fluid = make_fluid(box(4, 3, 5));
  perturb(*fluid, 2);
  const Vec3 g(1e-5, -2e-5, 3e-6);
  fluid->set_body_force(g);
  fluid->step();
  Vec3 last = fluid->total_momentum();
  for (int s = 0; s < 20; ++s) {
    fluid->step();
    const Vec3 now = fluid->total_momentum();
    EXPECT_LT((now - last - g * double(fluid->nodes())).norm(), 1e-15 * fluid->nodes()) << s;
    last = now;
  }
}

// The reaction of a point force ends up in the fluid whole, wherever the point is:
// half of it shows in the step that spreads it (u carries F/2), all of it after.
// Points across the periodic seams and between a wall and the first node centre.
TEST(Conservation, SpreadPointForceEntersTheFluidWhole) {
  const Vec3 F(2e-4, -1e-4, 3e-4);
  for (bool walls : {false, true}) {
    FluidParams p = box(5, 4, 6);
    p.walls[2].present = walls;
    for (const Vec3& x : {Vec3(2.3, 1.7, 3.1), Vec3(0.2, 3.9, 5.8), Vec3(4.9, -0.1, 0.2)}) {
      auto fluid = make_fluid(p);
      const Vec3 at[] = {x};
      const Vec3 force[] = {F};
      fluid->spread_force(at, force);
      fluid->step();
      EXPECT_LT((fluid->total_momentum() - 0.5 * F).norm(), 1e-18) << x.transpose();
      if (walls) continue;  // walls take up momentum as soon as populations stream
      fluid->step();
      EXPECT_LT((fluid->total_momentum() - F).norm(), 1e-18) << x.transpose();
    }
  }
}

// A closed cube with a moving lid (the box of the Stokes-drag case, driven):
// six walls, edge links leaving through two walls, and still no mass lost.
TEST(Conservation, ClosedCubeWithMovingLidKeepsMass) {
  FluidParams p = box(6, 6, 6);
  for (auto& w : p.walls) w.present = true;
  p.walls[2].u_high = {0.02, 0.01, 0.0};
  auto fluid = make_fluid(p);
  perturb(*fluid, 3);
  const double mass = fluid->total_mass();
  for (int s = 0; s < 101; ++s) fluid->step();
  EXPECT_NEAR(fluid->total_mass(), mass, 1e-12 * mass);
  EXPECT_EQ(fluid->health(), "");
  EXPECT_GT(fluid->velocity(3, 3, 5)[0], 0.0);  // the lid drags the fluid along
}

// A shear wave u_x = U sin(2 pi z / L) decays as exp(-nu k^2 t), nu = (tau - 1/2)/3.
TEST(Viscosity, ShearWaveDecaysAtTheLatticeViscosity) {
  for (Collision collision : {Collision::trt, Collision::bgk}) {
    const int L = 64;
    FluidParams p = box(2, 2, L, collision);
    p.tau = 0.8;
    auto fluid = make_fluid(p);
    const double k = 2 * M_PI / L, U = 1e-4;
    for (int z = 0; z < L; ++z)
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
          fluid->initialise_node(x, y, z, 1.0, Vec3(U * std::sin(k * (z + 0.5)), 0, 0));
    const int steps = 801;
    for (int s = 0; s < steps; ++s) fluid->step();
    // The fields of step n describe time n - 1.
    const double expected = U * std::exp(-test::viscosity(p.tau) * k * k * (steps - 1));
    double amplitude = 0;
    for (int z = 0; z < L; ++z)
      amplitude += 2.0 / L * fluid->velocity(0, 0, z)[0] * std::sin(k * (z + 0.5));
    // Lattice dispersion (O(k^2) in the rate) and the start without the
    // non-equilibrium stress leave ~0.1 %.
    EXPECT_NEAR(amplitude / expected, 1.0, 2e-3);
  }
}

// A lattice large enough to sweep on all threads, started from a perturbation and
// from its periodic translate, gives translated flows: every seam and end node of
// a row streams like the interior. With walls on z, translations along x and y.
TEST(Invariance, TranslatedStartGivesTranslatedFlow) {
  for (bool walls : {false, true}) {
    FluidParams p = box(16, 16, 16);
    p.walls[2].present = walls;
    p.walls[2].u_high = {0.01, 0, 0};
    auto fluid = make_fluid(p), shifted = make_fluid(p);
    const int shift[3] = {5, 1, walls ? 0 : 15};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    for (int k = 0; k < 16; ++k)
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
          const double rho = 1.0 + 0.05 * d(rng);
          const Vec3 u = Vec3(d(rng), d(rng), d(rng)) * 0.03;
          fluid->initialise_node(i, j, k, rho, u);
          shifted->initialise_node((i + shift[0]) % 16, (j + shift[1]) % 16, (k + shift[2]) % 16,
                                   rho, u);
        }
    for (int s = 0; s < 9; ++s) fluid->step(), shifted->step();
    double worst = 0;
    for (int k = 0; k < 16; ++k)
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
          worst = std::max(worst, (fluid->velocity(i, j, k) -
                                   shifted->velocity((i + shift[0]) % 16, (j + shift[1]) % 16,
                                                     (k + shift[2]) % 16))
                                      .norm());
    EXPECT_LT(worst, 1e-15) << walls;
  }
}

}  // namespace
