// DPD dissipation between DPs and membrane nodes: the pair formula, the cutoff, Newton's third
// law, and the effect's time-step bound with it.
#include <gtest/gtest.h>

#include <vector>

#include "solver/confinement/confinement_effect.hpp"
#include "solver/confinement/node_dissipation.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "tests/confinement/confinement_test_support.hpp"

namespace cytosol::confinement {
namespace {

using namespace testing_support;

const Domain kOpen{Vec3::Constant(50.0), {false, false, false}};

struct Pair {
  std::vector<Vec3> node_x{Vec3(5, 5, 5)}, node_v{Vec3(0.002, 0, 0)};
  std::vector<Vec3> dp_x, dp_v{Vec3(-0.001, 0.003, 0)};
  std::vector<Vec3> f_dp{Vec3::Zero()}, f_node{Vec3::Zero()};
  explicit Pair(const Vec3& offset) : dp_x{node_x[0] + offset} {}
  void apply(double gamma, double c_star) {
    const particles::DpdDissipative dpd(
        {.gamma_par = gamma, .gamma_perp = gamma, .cutoff_um = c_star});
    ContactList near;
    near.update(node_x, kOpen, dp_x, c_star);
    add_node_dissipation(dpd, near, node_x, node_v, kOpen, dp_x, dp_v, f_dp, f_node);
  }
};

TEST(NodeDissipation, DampsTheRelativeVelocityWithinTheCutoff) {
  Pair p(Vec3(0.3, -0.2, 0.1));
  p.apply(3.0, 0.625);
  const Vec3 expected = -3.0 * (p.dp_v[0] - p.node_v[0]);  // gamma_par = gamma_perp
  EXPECT_NEAR((p.f_dp[0] - expected).norm(), 0.0, 1e-15);
  EXPECT_EQ(p.f_node[0], -p.f_dp[0]);
}

TEST(NodeDissipation, VanishesBeyondTheCutoff) {
  Pair p(Vec3(0.0, 0.63, 0.0));
  p.apply(3.0, 0.625);
  EXPECT_EQ(p.f_dp[0], Vec3::Zero());
  EXPECT_EQ(p.f_node[0], Vec3::Zero());
}

// One DP `height_um` above the pole of a held 3 um sphere, moving along x against it.
struct DpAbovePole {
  Mesh sphere = make_sphere(3.0, 304);
  World world;
  explicit DpAbovePole(double height_um) {
    world.domain = Domain{Vec3::Constant(20.0), {false, false, false}};
    std::vector<Vec3> nodes;
    for (const Vec3& x : sphere.nodes) nodes.push_back(x + Vec3::Constant(10.0));
    world.points.push_back(point_set({Vec3(10.0, 10.0, 13.0 + height_um)}, "dps"));
    world.points.push_back(point_set(nodes, "sphere"));
    world.points[0].v[0] = Vec3(0.004, 0, 0);
  }
  Vec3 force(const ConfinementParams& p) {
    world.points[0].f[0] = Vec3::Zero();
    ConfinementEffect(0, 1, sphere, 1, p).add_forces(world);
    return world.points[0].f[0];
  }
  double dt_bound_us(const ConfinementParams& p) const {
    return ConfinementEffect(0, 1, sphere, 1, p).dt_bound_us(world);
  }
};

TEST(NodeDissipation, EntersTheEffectAndItsTimeStepBound) {
  // 0.3 um off the pole, within c*: the effect adds the dissipation to F*, and bounds dt by
  // m / (z gamma) as the DP pairs do.
  DpAbovePole d(0.3);
  const ConfinementParams slip = outer_confinement(0.5);
  ConfinementParams grip = slip;
  grip.gamma_dpd = 3.0;
  const Vec3 f_grip = d.force(grip) - d.force(slip);
  EXPECT_LT(f_grip.x(), 0.0);  // dragged back by the nodes it touches
  EXPECT_NEAR(f_grip.y(), 0.0, 1e-15);
  const double z = -f_grip.x() / (3.0 * 0.004);  // nodes within c*
  EXPECT_NEAR(z, std::round(z), 1e-9);
  EXPECT_GE(z, 1.0);
  EXPECT_LE(d.dt_bound_us(grip), 1.0 / (z * 3.0) + 1e-12);
  EXPECT_GT(d.dt_bound_us(slip), d.dt_bound_us(grip));
}

TEST(NodeDissipation, ReachesBeyondCStarWithTheDpPairsCutoff) {
  // c_dpd = 2 r_h = 1 um beyond c* = 0.625 um: a DP 0.8 um off the pole feels no F* but is
  // gripped, which needs the node grid binned at the larger reach.
  DpAbovePole d(0.8);
  ConfinementParams grip = outer_confinement(0.5);
  grip.gamma_dpd = 3.0;
  EXPECT_EQ(d.force(grip), Vec3::Zero());
  const double bound_at_c_star = d.dt_bound_us(grip);
  grip.c_dpd_um = 1.0;
  const Vec3 f = d.force(grip);
  EXPECT_LT(f.x(), 0.0);
  EXPECT_NEAR(f.z(), 0.0, 1e-15);  // no F*: dissipation alone
  EXPECT_LT(d.dt_bound_us(grip), bound_at_c_star);
}

TEST(NodeDissipation, TheEffectFindsEveryPairABruteForceSumDoes) {
  // DPs 0.3-1.2 um off a held sphere, gripped within c_dpd = 1 um > c* = 0.625 um: the effect's
  // grip on each DP (its force less F* alone) against the sum over every node.
  const Mesh sphere = make_sphere(3.0, 304);
  const Vec3 centre = Vec3::Constant(10.0);
  World world;
  world.domain = Domain{Vec3::Constant(20.0), {false, false, false}};
  std::vector<Vec3> nodes, dps;
  for (const Vec3& x : sphere.nodes) nodes.push_back(x + centre);
  for (const Vec3& p : in_ball(3000, centre, 4.2, 3))
    if ((p - centre).norm() > 3.3) dps.push_back(p);
  world.points.push_back(point_set(dps, "dps"));
  world.points.push_back(point_set(nodes, "sphere"));
  for (std::size_t i = 0; i < dps.size(); ++i)
    world.points[0].v[i] = Vec3(0.004, -0.001 * double(i % 3), 0.002);
  ConfinementParams slip = outer_confinement(0.5);
  ConfinementParams grip = slip;
  grip.gamma_dpd = 3.0;
  grip.c_dpd_um = 1.0;
  ConfinementEffect(0, 1, sphere, 1, slip).add_forces(world);
  const std::vector<Vec3> f_central = world.points[0].f;
  for (Vec3& f : world.points[0].f) f = Vec3::Zero();
  ConfinementEffect(0, 1, sphere, 1, grip).add_forces(world);
  std::size_t gripped = 0;
  for (std::size_t i = 0; i < dps.size(); ++i) {
    Vec3 expected = Vec3::Zero();
    for (const Vec3& y : nodes)
      if ((dps[i] - y).norm() < 1.0) expected -= 3.0 * world.points[0].v[i];  // nodes held
    gripped += expected.norm() > 0 ? 1 : 0;
    EXPECT_NEAR((world.points[0].f[i] - f_central[i] - expected).norm(), 0.0, 1e-12) << i;
  }
  EXPECT_GT(gripped, 100u);
}

}  // namespace
}  // namespace cytosol::confinement
