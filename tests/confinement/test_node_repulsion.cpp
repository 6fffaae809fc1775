// F*_soft between DPs and membrane nodes: the formula, F = -grad U, Newton's third law, the
// singular contact, and the node grid against a brute-force sum.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/confinement/node_repulsion.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "tests/confinement/confinement_test_support.hpp"

namespace cytosol::confinement {
namespace {

using namespace testing_support;

const Domain kOpen{Vec3::Constant(50.0), {false, false, false}};
const ConfinementParams kInner = inner_confinement(0.2);

struct Forces {
  std::vector<Vec3> dp, node;
  Contacts contacts;
};

Forces forces(const ConfinementParams& p, std::span<const Vec3> dps, std::span<const Vec3> nodes,
              const Domain& domain = kOpen) {
  ContactList near;
  near.update(nodes, domain, dps, p.c_star_um);
  Forces out{std::vector<Vec3>(dps.size(), Vec3::Zero()),
             std::vector<Vec3>(nodes.size(), Vec3::Zero()),
             {}};
  out.contacts = add_node_repulsion(p.force(), near, nodes, domain, dps, out.dp, out.node,
                                    p.close_fraction * p.c_star_um);
  return out;
}

// DPs scattered around a 3 um sphere's membrane, half of them within c* of a node.
struct NearMembrane : testing::Test {
  Mesh sphere = make_sphere(3.0, 304);
  std::vector<Vec3> dps;
  NearMembrane() {
    for (const Vec3& p : in_ball(400, Vec3::Zero(), 3.5, 1))
      if (p.norm() > 2.5) dps.push_back(p);
  }
};

TEST(NodeRepulsion, MatchesTheFormulaOnOnePair) {
  const std::vector<Vec3> node{Vec3(1.0, 2.0, 3.0)};
  const Vec3 r_hat = Vec3(1.0, -2.0, 2.0) / 3.0;
  const std::vector<Vec3> dp{node[0] + 0.3 * r_hat};
  const Forces f = forces(kInner, dp, node);
  const double expected = 0.02 * 1.5 / std::pow(0.3, 2.5);  // a* n* / d^(n*+1)
  EXPECT_NEAR((f.dp[0] - expected * r_hat).norm(), 0.0, 1e-14 * expected);
  EXPECT_EQ(f.node[0], -f.dp[0]);
  EXPECT_EQ(f.contacts.count, 1u);
  EXPECT_DOUBLE_EQ(f.contacts.d_min_um, 0.3);
}

TEST(NodeRepulsion, VanishesFromTheCutoffOn) {
  const std::vector<Vec3> node{Vec3::Zero()};
  const std::vector<Vec3> dp{Vec3(0.4, 0.0, 0.0), Vec3(0.0, 0.0, 0.41)};  // c* = 2 r_h = 0.4
  const Forces f = forces(kInner, dp, node);
  EXPECT_EQ(f.contacts.count, 0u);
  EXPECT_EQ(f.dp[0], Vec3::Zero());
  EXPECT_EQ(f.node[0], Vec3::Zero());
}

TEST_F(NearMembrane, MatchesABruteForceSum) {
  const Forces f = forces(kInner, dps, sphere.nodes);
  const particles::SoftSphere force = kInner.force();
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < dps.size(); ++i) {
    Vec3 expected = Vec3::Zero();
    for (const Vec3& y : sphere.nodes) {
      const Vec3 r = dps[i] - y;
      if (r.norm() < kInner.c_star_um) ++pairs;
      expected += force.force_nN(r.norm()) * r.normalized();
    }
    ASSERT_LT((f.dp[i] - expected).norm(), 1e-12 * (1.0 + expected.norm())) << "DP " << i;
  }
  EXPECT_EQ(f.contacts.count, pairs);
  EXPECT_GT(pairs, 50u);
}

TEST_F(NearMembrane, IsMinusTheGradientOfItsEnergy) {
  // Without DPs within the finite-difference step of the cutoff, where U jumps.
  std::erase_if(dps, [&](const Vec3& x) {
    for (const Vec3& y : sphere.nodes)
      if (std::abs((x - y).norm() - kInner.c_star_um) < 1e-4) return true;
    return false;
  });
  const Forces f = forces(kInner, dps, sphere.nodes);
  const double h = 1e-6;
  const auto check = [&](std::vector<Vec3>& moved, const std::vector<Vec3>& force, bool dp_side) {
    const auto energy = [&] {
      return dp_side ? brute_energy(kInner, moved, sphere.nodes) : brute_energy(kInner, dps, moved);
    };
    for (std::size_t i = 0; i < moved.size(); i += 7)
      for (int k = 0; k < 3; ++k) {
        const double x0 = moved[i][k];
        moved[i][k] = x0 + h;
        const double up = energy();
        moved[i][k] = x0 - h;
        const double down = energy();
        moved[i][k] = x0;
        ASSERT_NEAR(force[i][k], -(up - down) / (2.0 * h), 1e-5 * (1.0 + force[i].norm()))
            << (dp_side ? "DP " : "node ") << i << " axis " << k;
      }
  };
  std::vector<Vec3> moved = dps;
  check(moved, f.dp, true);
  moved = sphere.nodes;
  check(moved, f.node, false);
  EXPECT_GT(f.contacts.count, 50u);
}

TEST_F(NearMembrane, ConservesMomentumAndAngularMomentum) {
  const Forces f = forces(kInner, dps, sphere.nodes);
  const Vec3 net_force = net(f.dp) + net(f.node);
  Vec3 torque = Vec3::Zero();
  double largest = 0.0;
  for (std::size_t i = 0; i < dps.size(); ++i) {
    torque += dps[i].cross(f.dp[i]);
    largest = std::max(largest, f.dp[i].norm());
  }
  for (std::size_t j = 0; j < sphere.nodes.size(); ++j) torque += sphere.nodes[j].cross(f.node[j]);
  EXPECT_LT(net_force.norm(), 1e-13 * largest * dps.size());
  EXPECT_LT(torque.norm(), 1e-12 * largest * dps.size());
}

TEST(NodeRepulsion, ADpOnANodeStaysFinite) {
  const std::vector<Vec3> node{Vec3(1.0, 1.0, 1.0), Vec3(1.3, 1.0, 1.0)};
  const std::vector<Vec3> dp{node[0], node[0] + Vec3(0.0, 1e-13, 0.0)};
  const Forces f = forces(kInner, dp, node);
  for (const auto* set : {&f.dp, &f.node})
    for (const Vec3& v : *set) ASSERT_TRUE(v.allFinite());
  EXPECT_GT(f.dp[0].x(), 0.0);      // exactly coincident: along +x
  EXPECT_GT(f.dp[1].y(), 0.0);      // nearly: along the separation
  EXPECT_EQ(f.contacts.close, 2u);  // both on node 0, 0.3 um from node 1
  EXPECT_LT((net(f.dp) + net(f.node)).norm(), 1e-12 * f.dp[0].norm());
}

TEST_F(NearMembrane, TakesTheDpsInTheirNearestPeriodicImage) {
  const Domain box{Vec3::Constant(20.0), {true, true, false}};
  std::vector<Vec3> shifted = dps;
  for (Vec3& p : shifted) p += Vec3(20.0, -40.0, 0.0);
  const Forces here = forces(kInner, dps, sphere.nodes, box);
  const Forces there = forces(kInner, shifted, sphere.nodes, box);
  EXPECT_EQ(here.contacts.count, there.contacts.count);
  for (std::size_t i = 0; i < dps.size(); ++i) ASSERT_LT((here.dp[i] - there.dp[i]).norm(), 1e-9);
}

TEST(NodeRepulsion, HeldNodesTakeNoReaction) {
  const std::vector<Vec3> node{Vec3::Zero()};
  const std::vector<Vec3> dp{Vec3(0.2, 0.0, 0.0)};
  ContactList near;
  near.update(node, kOpen, dp, 0.4);
  std::vector<Vec3> f(1, Vec3::Zero());
  add_node_repulsion(kInner.force(), near, node, kOpen, dp, f, {}, 0.0);
  EXPECT_GT(f[0].x(), 0.0);
}

}  // namespace
}  // namespace cytosol::confinement
