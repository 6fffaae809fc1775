// The trilinear stencil shared by interpolation and spreading.
#include <gtest/gtest.h>

#include <random>

#include "solver/fluid/stencil.hpp"
#include "tests/fluid/fluid_cases.hpp"

namespace {

using namespace cytosol;

FluidParams walled_box() {
  FluidParams p;
  p.n = {6, 5, 7};
  p.walls[2].present = true;
  return p;
}

TEST(Stencil, WeightsSumToOneEverywhere) {
  const Box box(walled_box());
  for (const Vec3& x :
       {Vec3(0.5, 0.5, 0.5), Vec3(-0.3, 5.2, 0.1), Vec3(6.7, 2.5, 7.4), Vec3(13.1, -9.9, -2.0)}) {
    const Stencil s = trilinear_stencil(box, x);
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
      sum += s.weight[c];
      EXPECT_GE(s.node[c], 0);
      EXPECT_LT(s.node[c], box.nodes());
    }
    EXPECT_NEAR(sum, 1.0, 1e-15) << x.transpose();
  }
}

TEST(Stencil, ClampsToTheFirstLayerAtAWall) {
  const Box box(walled_box());
  for (double z : {0.3, 0.0, -0.4}) {  // between the wall and node 0's centre, or beyond
    const Stencil s = trilinear_stencil(box, Vec3(2.5, 1.5, z));  // on a node centre in x, y
    double on_first_layer = 0;
    for (int c = 0; c < 8; ++c)
      if (s.node[c] == box.node(2, 1, 0)) on_first_layer += s.weight[c];
    EXPECT_NEAR(on_first_layer, 1.0, 1e-15) << z;
  }
}

TEST(Stencil, RejectsNonFinitePoints) {
  const Box box(walled_box());
  EXPECT_THROW(trilinear_stencil(box, Vec3(1.0, std::nan(""), 2.0)), std::invalid_argument);
}

// u = A x + b, set node by node, is reproduced exactly between node centres,
// and periodic images of a point see the same velocity.
TEST(Interpolation, ExactForALinearFieldAwayFromWalls) {
  FluidParams p = walled_box();
  auto fluid = make_fluid(p);
  Mat3 A;
  A << 1e-3, -2e-3, 5e-4, 3e-4, 1e-3, -1e-3, 2e-3, 4e-4, -5e-4;
  const Vec3 b(1e-3, -1e-3, 2e-3);
  const auto& n = p.n;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        fluid->initialise_node(i, j, k, 1.0, A * Vec3(i + 0.5, j + 0.5, k + 0.5) + b);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> within(0.5, 1.0);
  std::vector<Vec3> x, image;
  for (int s = 0; s < 50; ++s) {
    // Within the node centres 0.5 .. n - 0.5 on every axis: no wrap, no clamp.
    const Vec3 at(0.5 + (n[0] - 1) * (within(rng) - 0.5) * 2,
                  0.5 + (n[1] - 1) * (within(rng) - 0.5) * 2,
                  0.5 + (n[2] - 1) * (within(rng) - 0.5) * 2);
    x.push_back(at);
    image.push_back(at + Vec3(-2.0 * n[0], 3.0 * n[1], 0.0));
  }
  std::vector<Vec3> u(x.size()), u_image(x.size());
  fluid->interpolate_velocity(x, u);
  fluid->interpolate_velocity(image, u_image);
  for (std::size_t s = 0; s < x.size(); ++s) {
    EXPECT_LT((u[s] - (A * x[s] + b)).norm(), 1e-15) << x[s].transpose();
    EXPECT_LT((u_image[s] - u[s]).norm(), 1e-15) << x[s].transpose();
  }
}

TEST(Interpolation, RejectsSpansOfUnequalSize) {
  auto fluid = make_fluid(walled_box());
  std::vector<Vec3> x(3, Vec3::Constant(1.0)), u(2);
  EXPECT_THROW(fluid->interpolate_velocity(x, u), std::invalid_argument);
  EXPECT_THROW(fluid->spread_force(x, u), std::invalid_argument);
}

// The coupling reads the populations the next step will collide, j / rho, while
// velocity() is the field of the last step, (j + F/2) / rho one step earlier. In a
// uniformly forced periodic box at rest, after n steps: n g against (n - 1/2) g.
TEST(Interpolation, ReadsTheStreamedVelocityWithoutTheHalfForce) {
  FluidParams p;
  p.n = {4, 3, 5};
  auto fluid = make_fluid(p);
  const Vec3 g(1e-5, 0, -2e-5);
  fluid->set_body_force(g);
  const Vec3 x[] = {Vec3(1.2, 0.4, 4.9)};
  Vec3 u[1];
  for (int n = 1; n <= 4; ++n) {
    fluid->step();
    fluid->interpolate_velocity(x, u);
    EXPECT_LT((u[0] - n * g).norm(), 1e-18) << n;
    EXPECT_LT((fluid->velocity(1, 0, 4) - (n - 0.5) * g).norm(), 1e-18) << n;
  }
}

// Without a force a collision keeps each node's density and momentum, so the
// streamed velocity the coupling reads before a step is the velocity of that
// step's collision (velocity(), through the scalar links of lb_fields.cpp): at
// every node, the row ends among them, at either sweep parity, with the row ends'
// x-links wrapping or bouncing off a moving wall; read by all nodes at once (the
// whole field) and node by node (the rows asked for).
TEST(Interpolation, ReadsTheVelocityTheNextCollisionStartsFrom) {
  FluidParams wrapped = walled_box(), bounced = walled_box();
  wrapped.walls[2].u_high = {0.01, 0.0, 0.0};
  bounced.walls[2].present = false;
  bounced.walls[0].present = true;
  bounced.walls[0].u_low = {0.0, 0.01, -0.01};
  for (const FluidParams& p : {wrapped, bounced}) {
    auto whole = make_fluid(p), one_by_one = make_fluid(p);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    std::vector<Vec3> centres;
    for (int k = 0; k < p.n[2]; ++k)
      for (int j = 0; j < p.n[1]; ++j)
        for (int i = 0; i < p.n[0]; ++i) {
          const double rho = 1.0 + 0.02 * d(rng);
          const Vec3 u = Vec3(d(rng), d(rng), d(rng)) * 0.02;
          whole->initialise_node(i, j, k, rho, u);
          one_by_one->initialise_node(i, j, k, rho, u);
          centres.emplace_back(i + 0.5, j + 0.5, k + 0.5);
        }
    std::vector<Vec3> u(centres.size()), u_one(centres.size());
    for (int s = 0; s < 2; ++s) {
      whole->step();
      one_by_one->step();
      whole->interpolate_velocity(centres, u);
      for (std::size_t n = 0; n < centres.size(); ++n)
        one_by_one->interpolate_velocity(std::span(&centres[n], 1), std::span(&u_one[n], 1));
      whole->step();
      for (std::size_t n = 0; n < centres.size(); ++n) {
        const Vec3 collided =
            whole->velocity(int(centres[n][0]), int(centres[n][1]), int(centres[n][2]));
        EXPECT_LT((u[n] - collided).norm(), 1e-16) << s << " " << centres[n].transpose();
        EXPECT_EQ(u_one[n], u[n]) << s << " " << centres[n].transpose();
        EXPECT_GT(u[n].norm(), 1e-4);
      }
      one_by_one->step();
    }
  }
}

}  // namespace
