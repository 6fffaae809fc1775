// The DP-node contact list: while the DPs and nodes move less than its skin, it gives every
// pair a fresh brute-force search finds without listing anew; past the skin it lists anew;
// and on the listing's positions it gives the pairs in a grid search's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "solver/confinement/contact_list.hpp"
#include "solver/confinement/node_repulsion.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "tests/confinement/confinement_test_support.hpp"

namespace cytosol::confinement {
namespace {

using namespace testing_support;

using Pairs = std::vector<std::pair<std::size_t, std::uint32_t>>;

const Domain kBox{Vec3::Constant(9.0), {true, true, false}};
constexpr double kReach = 0.5;

Pairs listed(const ContactList& near, std::span<const Vec3> nodes, std::span<const Vec3> dps) {
  Pairs out;
  near.for_each_contact(
      nodes, kBox, dps, kReach,
      [&](std::size_t i, std::uint32_t j, const Vec3&, double) { out.emplace_back(i, j); });
  return out;
}

Pairs brute_force(std::span<const Vec3> nodes, std::span<const Vec3> dps) {
  Pairs out;
  for (std::size_t i = 0; i < dps.size(); ++i)
    for (std::uint32_t j = 0; j < nodes.size(); ++j)
      if (kBox.separation(dps[i], nodes[j]).squaredNorm() < kReach * kReach) out.emplace_back(i, j);
  return out;
}

// Every point moved by `step_um` in a random direction.
void jiggle(std::vector<Vec3>& x, double step_um, std::mt19937& rng) {
  std::normal_distribution<double> g;
  for (Vec3& p : x) p += step_um * Vec3(g(rng), g(rng), g(rng)).normalized();
}

TEST(ContactList, HoldsEveryPairWithinTheReachUntilThePointsPassTheSkin) {
  // A 3 um sphere across the periodic x and y faces, DPs about its membrane in any image.
  const Vec3 centre(8.5, 0.2, 4.5);
  std::vector<Vec3> nodes = make_sphere(3.0, 304).nodes;
  for (Vec3& x : nodes) x += centre;
  std::vector<Vec3> dps;
  for (const Vec3& p : in_ball(600, centre, 3.6, 2))
    if ((p - centre).norm() > 2.4) dps.push_back(kBox.fold(p));
  ContactList near;
  near.update(nodes, kBox, dps, kReach);
  ASSERT_GT(brute_force(nodes, dps).size(), 100u);
  NodeGrid grid;
  grid.build(nodes, kReach);
  Pairs searched;
  for_each_contact(
      grid, nodes, kBox, dps, kReach,
      [&](std::size_t i, std::uint32_t j, const Vec3&, double) { searched.emplace_back(i, j); });
  EXPECT_EQ(listed(near, nodes, dps), searched);
  std::mt19937 rng(5);
  const double skin = ContactList::skin_fraction * kReach;
  // A point moves 0.02 um a step, a pair 0.04: the skin (0.1) holds two steps.
  for (int k = 0; k < 4; ++k) {
    jiggle(dps, 0.2 * skin, rng);
    jiggle(nodes, 0.2 * skin, rng);
    near.update(nodes, kBox, dps, kReach);
    EXPECT_EQ(near.listings(), k < 2 ? 1u : 2u) << k;
    Pairs now = listed(near, nodes, dps);
    std::sort(now.begin(), now.end());
    EXPECT_EQ(now, brute_force(nodes, dps)) << k;
  }
  EXPECT_THROW(near.update(nodes, kBox, dps, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace cytosol::confinement
