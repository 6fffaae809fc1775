// Stencils located once and shared by interpolation and spreading, and the slab
// colouring that lets the spread run on threads in a fixed order.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <set>

#include "solver/fluid/stencil.hpp"

namespace {

using namespace cytosol;

std::vector<Vec3> random_points(const std::array<int, 3>& n, std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 1.2);  // across the seams and walls too
  std::vector<Vec3> x(count);
  for (Vec3& at : x) at = Vec3(u(rng) * n[0], u(rng) * n[1], u(rng) * n[2]);
  return x;
}

// The z layers each slab writes, for every slab count parity, periodic and walled:
// two slabs of one colour never share a layer, so they never share a node.
TEST(PointStencils, SlabsOfOneColourWriteDisjointLayers) {
  for (int nz = 1; nz <= 9; ++nz) {
    for (bool walls : {false, true}) {
      FluidParams p;
      p.n = {3, 3, nz};
      p.walls[2].present = walls;
      const Box box(p);
      PointStencils at;
      locate_points(box, random_points(p.n, 400, nz), at);
      std::vector<std::set<int>> layers(at.slabs());
      std::size_t grouped = 0;
      for (int slab = 0; slab < at.slabs(); ++slab) {
        for (std::size_t k = at.slab_begin(slab); k < at.slab_begin(slab + 1); ++k, ++grouped) {
          const AxisStencil& z = at.stencil(k).axis[2];
          layers[slab].insert({z.lo, z.hi});
        }
      }
      EXPECT_EQ(grouped, at.size());
      for (int a = 0; a < at.slabs(); ++a)
        for (int b = a + 1; b < at.slabs(); ++b) {
          if (at.colour(a) != at.colour(b)) continue;
          for (int layer : layers[a])
            EXPECT_EQ(layers[b].count(layer), 0u)
                << "nz " << nz << " walls " << walls << " slabs " << a << ", " << b;
        }
    }
  }
}

TEST(PointStencils, AgreeWithTheEightNodeStencil) {
  FluidParams p;
  p.n = {6, 5, 7};
  p.walls[2].present = true;
  const Box box(p);
  const std::vector<Vec3> x = random_points(p.n, 50, 2);
  PointStencils at;
  locate_points(box, x, at);
  std::vector<int> seen(x.size(), 0);
  for (std::size_t k = 0; k < at.size(); ++k) {
    ++seen[at.point(k)];
    const Stencil s = trilinear_stencil(box, x[at.point(k)]);
    int corner = 0;
    at.stencil(k).for_each_corner([&](int a, int b, int c, double weight) {
      EXPECT_EQ(box.node(a, b, c), s.node[corner]);
      EXPECT_EQ(weight, s.weight[corner++]);
    });
  }
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(seen[i], 1) << i;  // every point once
}

TEST(PointStencils, RejectNonFinitePointsBeforeAnyWork) {
  FluidParams p;
  p.n = {4, 4, 4};
  std::vector<Vec3> x = random_points(p.n, 10, 3);
  x[7] = Vec3(1.0, std::nan(""), 2.0);
  PointStencils at;
  EXPECT_THROW(locate_points(Box(p), x, at), std::invalid_argument);
}

// Many points spread on the threads: the flow is the same bit for bit on one
// thread and on two, and the fluid receives the whole force.
TEST(PointStencils, ThreadedSpreadIsDeterministicAndConservative) {
  FluidParams p;
  p.n = {24, 20, 17};  // an odd slab count on a periodic axis: three colours
  const std::vector<Vec3> x = random_points(p.n, 20000, 4);
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1e-5);
  std::vector<Vec3> F(x.size());
  Vec3 total = Vec3::Zero();
  for (Vec3& f : F) total += (f = Vec3(g(rng), g(rng), g(rng)));
  std::vector<std::unique_ptr<Fluid>> runs;
  const int threads = omp_get_max_threads();
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    runs.push_back(make_fluid(p));
    runs.back()->spread_force(x, F);
    runs.back()->step();
  }
  omp_set_num_threads(threads);
  EXPECT_LT((runs[0]->total_momentum() - 0.5 * total).norm(), 1e-15);
  for (int k = 0; k < p.n[2]; ++k)
    for (int j = 0; j < p.n[1]; ++j)
      for (int i = 0; i < p.n[0]; ++i)
        ASSERT_EQ(runs[0]->velocity(i, j, k), runs[1]->velocity(i, j, k))
            << i << " " << j << " " << k;
}

}  // namespace

namespace {
// A force from the interpolated velocity and the point's index, recording the velocity.
struct Recording final : PointExchange {
  std::vector<Vec3> u;
  void forces(const PointStencils& at, std::size_t begin, std::span<const Vec3> u_at,
              std::span<Vec3> F) override {
    for (std::size_t j = 0; j < u_at.size(); ++j) {
      const std::size_t i = at.point(begin + j);
      u[i] = u_at[j];
      F[j] = -0.1 * u_at[j] + 1e-6 * Vec3(double(i % 3), double(i % 5), double(i % 7));
    }
  }
};
}  // namespace

// The one-pass exchange is interpolate_velocity, then spread_force of the forces made of
// those velocities, bit for bit: for few points (each node's velocity on its own) and for
// many (the whole field), on the threads.
TEST(PointStencils, TheExchangeIsInterpolationThenSpread) {
  FluidParams p;
  p.n = {24, 20, 17};
  p.walls[1].present = true;
  for (std::size_t count : {std::size_t(30), std::size_t(20000)}) {
    const std::vector<Vec3> x = random_points(p.n, count, 6);
    auto fused = make_fluid(p), apart = make_fluid(p);
    for (Fluid* f : {fused.get(), apart.get()}) {
      f->set_body_force(Vec3(1e-5, 0.0, 2e-5));
      f->step();
    }
    PointStencils at;
    fused->locate(x, at);
    Recording rule;
    rule.u.resize(count);
    fused->exchange(at, rule);
    std::vector<Vec3> u(count), F(count);
    apart->interpolate_velocity(at, u);
    for (std::size_t i = 0; i < count; ++i)
      F[i] = -0.1 * u[i] + 1e-6 * Vec3(double(i % 3), double(i % 5), double(i % 7));
    apart->spread_force(at, F);
    for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(rule.u[i], u[i]) << count << " " << i;
    fused->step(), apart->step();
    for (int k = 0; k < p.n[2]; ++k)
      for (int j = 0; j < p.n[1]; ++j)
        for (int i = 0; i < p.n[0]; ++i)
          ASSERT_EQ(fused->velocity(i, j, k), apart->velocity(i, j, k)) << count;
  }
}
