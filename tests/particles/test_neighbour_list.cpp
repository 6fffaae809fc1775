#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "solver/particles/brute_force.hpp"
#include "solver/particles/neighbour_list.hpp"

namespace cytosol::particles {
namespace {

struct Config {
  Vec3 length_um;
  std::array<bool, 3> periodic;
  double cutoff_um;
  std::size_t n;
};

// Uniform points; on periodic axes some lie whole box lengths away (the scene does not
// fold), on bounded axes a few lie slightly outside.
std::vector<Vec3> random_points(const Config& c, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> shift(-2, 2);
  std::vector<Vec3> x(c.n);
  for (Vec3& p : x)
    for (int k = 0; k < 3; ++k) {
      p[k] = u(rng) * c.length_um[k];
      if (c.periodic[k])
        p[k] += shift(rng) * c.length_um[k];
      else if (u(rng) < 0.02)
        p[k] += (u(rng) - 0.5) * 0.2 * c.cutoff_um;
    }
  return x;
}

std::vector<PointPair> list_pairs(const NeighbourList& list, const Domain& d,
                                  std::span<const Vec3> x, double cutoff) {
  std::vector<PointPair> pairs;
  list.for_each_candidate([&](std::uint32_t i, std::uint32_t j) {
    if (d.separation(x[i], x[j]).norm() < cutoff)
      pairs.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

class AgainstBruteForce : public ::testing::TestWithParam<Config> {};

TEST_P(AgainstBruteForce, ListsExactlyTheBruteForcePairs) {
  const Config c = GetParam();
  const Domain d{c.length_um, c.periodic};
  const std::uint64_t seeds = c.n > 5000 ? 1 : 3;  // brute force is O(N^2)
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const auto x = random_points(c, seed);
    const auto expected = brute_force_pairs(d, x, c.cutoff_um);
    NeighbourList exact(c.cutoff_um, 0.0);
    exact.update(d, x);
    EXPECT_EQ(exact.candidate_pairs(), expected.size());
    EXPECT_EQ(list_pairs(exact, d, x, c.cutoff_um), expected) << "seed " << seed;
    NeighbourList skinned(c.cutoff_um, 0.3 * c.cutoff_um);
    skinned.update(d, x);
    EXPECT_EQ(list_pairs(skinned, d, x, c.cutoff_um), expected) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Boxes, AgainstBruteForce,
    ::testing::Values(
        Config{{2, 2, 2}, {true, true, true}, 0.4, 300},        // 5 cells a side
        Config{{1, 1, 1}, {true, true, true}, 0.4, 200},        // 2 cells a side
        Config{{1.3, 1.3, 1.3}, {true, true, true}, 0.4, 200},  // 3 cells a side
        Config{{0.9, 2.0, 1.2}, {true, true, true}, 0.4, 200},  // 2, 5 and 3 cells
        Config{{0.5, 0.5, 3.0}, {true, true, true}, 0.4, 150},  // 1 cell across: L < 2c
        Config{{2, 2, 2}, {true, false, false}, 0.4, 300},      // walls in y and z
        Config{{1, 1, 1}, {false, false, false}, 0.4, 200},     // closed 2-cell box
        Config{{1.3, 0.9, 5.0}, {false, true, false}, 0.4, 400},
        Config{{7.3, 7.3, 7.3}, {true, true, true}, 1.0, 400},  // sparse
        Config{{40, 40, 40}, {true, false, true}, 1.0, 30},     // very sparse: big cells
        Config{{20, 20, 20}, {true, true, true}, 1.0, 9000}));  // two chunks, parallel

TEST(NeighbourList, ReusedWithinHalfTheSkinAndStillExact) {
  const Config c{{3, 3, 3}, {true, true, false}, 0.4, 500};
  const Domain d{c.length_um, c.periodic};
  auto x = random_points(c, 7);
  NeighbourList list(c.cutoff_um, 0.1);
  EXPECT_TRUE(list.update(d, x));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int step = 0; step < 30; ++step) {
    for (Vec3& p : x) p += 0.01 * Vec3(u(rng), u(rng), u(rng));
    list.update(d, x);
    ASSERT_EQ(list_pairs(list, d, x, c.cutoff_um), brute_force_pairs(d, x, c.cutoff_um))
        << "step " << step;
  }
  EXPECT_GT(list.builds(), 1u);
  EXPECT_LT(list.builds(), 30u);
}

TEST(NeighbourList, RebuildsWhenTheDomainOrSizeChanges) {
  const Config c{{2, 2, 2}, {true, true, true}, 0.4, 100};
  auto x = random_points(c, 9);
  NeighbourList list(0.4, 0.1);
  EXPECT_TRUE(list.update(Domain{c.length_um, c.periodic}, x));
  EXPECT_FALSE(list.update(Domain{c.length_um, c.periodic}, x));
  EXPECT_TRUE(list.update(Domain{c.length_um, {true, false, true}}, x));
  x.pop_back();
  EXPECT_TRUE(list.update(Domain{c.length_um, {true, false, true}}, x));
}

TEST(NeighbourList, CoincidentAndNonFinitePointsAreBinned) {
  const Domain d{Vec3::Constant(2.0), {true, true, true}};
  std::vector<Vec3> x = {Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1.0000001),
                         Vec3(std::nan(""), 0, 0)};
  NeighbourList list(0.4, 0.0);
  list.update(d, x);
  EXPECT_EQ(list_pairs(list, d, x, 0.4), (std::vector<PointPair>{{0, 1}, {0, 2}, {1, 2}}));
}

TEST(CellGrid, GroupsPointsByCellInAscendingOrder) {
  const Domain d{Vec3::Constant(2.0), {true, true, true}};
  const std::vector<Vec3> x = {Vec3(1.9, 0.1, 0.1), Vec3(0.1, 0.1, 0.1), Vec3(0.2, 0.1, 0.1),
                               Vec3(-0.1, 0.1, 0.1)};
  CellGrid g;
  g.build(d, 0.5, x);
  EXPECT_EQ(g.cells(), 27u);  // four points: capped at about 2N + 27 cells
  const std::vector<std::uint32_t> order(g.order().begin(), g.order().end());
  EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 2, 0, 3}));
  std::array<std::size_t, 27> adj{};
  EXPECT_EQ(g.adjacent(0, adj), 27);
}

}  // namespace
}  // namespace cytosol::particles
