// The equilibrium's moments, and that it is a fixed point of the collision.
#include <gtest/gtest.h>

#include <array>

#include "solver/fluid/collision.hpp"
#include "solver/fluid/equilibrium.hpp"

namespace {

using namespace cytosol;
using d3q19::c;
using d3q19::Q;

struct State {
  double rho;
  double u[3];
};
constexpr State states[] = {
    {1.0, {0, 0, 0}}, {1.05, {0.02, -0.03, 0.01}}, {0.9, {0.1, 0.0, -0.07}}};

TEST(Equilibrium, WeightsAndVelocitySet) {
  double sum_w = 0;
  for (int q = 0; q < Q; ++q) {
    sum_w += d3q19::w[q];
    for (int a = 0; a < 3; ++a) EXPECT_EQ(c[d3q19::opposite(q)][a], -c[q][a]);
  }
  EXPECT_NEAR(sum_w, 1.0, 1e-15);
}

TEST(Equilibrium, MomentsAreDensityMomentumAndStress) {
  for (const State& s : states) {
    double rho = 0, j[3] = {}, pi[3][3] = {};
    for (int q = 0; q < Q; ++q) {
      const double f = equilibrium(q, s.rho, s.u[0], s.u[1], s.u[2]);
      rho += f;
      for (int a = 0; a < 3; ++a) {
        j[a] += c[q][a] * f;
        for (int b = 0; b < 3; ++b) pi[a][b] += c[q][a] * c[q][b] * f;
      }
    }
    EXPECT_NEAR(rho, s.rho, 1e-15);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(j[a], s.rho * s.u[a], 1e-15);
      for (int b = 0; b < 3; ++b)
        EXPECT_NEAR(pi[a][b], s.rho * (s.u[a] * s.u[b] + (a == b ? d3q19::cs2 : 0.0)), 1e-15);
    }
  }
}

// Collides one node held in `f` (deviations) in place.
void collide_node(std::array<double, Q>& f, const Relaxation<double>& r, const double force[3]) {
  NodeSpan<double> s;
  for (int q = 0; q < Q; ++q) s.pop[q] = &f[q], s.shift[q] = 0;
  for (int a = 0; a < 3; ++a) s.force[a] = &force[a];
  s.count = 1;
  collide(s, r);
  // The collision stores f*_p in slot opposite(p) (the AA even sweep).
  std::array<double, Q> post;
  for (int p = 0; p < Q; ++p) post[p] = f[d3q19::opposite(p)];
  f = post;
}

TEST(Equilibrium, IsAFixedPointOfBgkAndTrt) {
  const double no_force[3] = {0, 0, 0};
  for (const Relaxation<double>& r :
       {Relaxation<double>{1 / 0.7, 1 / 0.7, {}}, Relaxation<double>{1 / 1.7, 1 / 0.65, {}}}) {
    for (const State& s : states) {
      std::array<double, Q> f;
      for (int q = 0; q < Q; ++q) f[q] = equilibrium_deviation(q, s.rho, s.u[0], s.u[1], s.u[2]);
      const std::array<double, Q> before = f;
      collide_node(f, r, no_force);
      for (int q = 0; q < Q; ++q) EXPECT_NEAR(f[q], before[q], 1e-16);
    }
  }
}

// The fields rest on this: u = (sum c f* - F/2) / rho after the collision (lb_fields.cpp).
TEST(Equilibrium, GuoForcingAddsTheForceToTheMomentum) {
  const double force[3] = {1e-3, -2e-3, 5e-4};
  const Relaxation<double> r{1 / 0.9, 1 / 0.6, {1e-4, 0, 0}};
  const State s = states[1];
  std::array<double, Q> f;
  for (int q = 0; q < Q; ++q) f[q] = equilibrium_deviation(q, s.rho, s.u[0], s.u[1], s.u[2]);
  collide_node(f, r, force);
  double rho = 0, j[3] = {};
  for (int q = 0; q < Q; ++q) {
    rho += d3q19::w[q] + f[q];
    for (int a = 0; a < 3; ++a) j[a] += c[q][a] * f[q];
  }
  const double F[3] = {force[0] + r.body[0], force[1], force[2]};
  EXPECT_NEAR(rho, s.rho, 1e-15);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], s.rho * s.u[a] + F[a], 1e-16);
}

}  // namespace
