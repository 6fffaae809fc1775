#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <random>

#include "solver/particles/particle_effect.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::particles {
namespace {

World suspension(const Domain& domain, double phi, double r_h, std::uint64_t seed) {
  World w;
  w.domain = domain;
  PointSet set;
  set.name = "dps";
  const double v_dp = 4.0 / 3.0 * M_PI * r_h * r_h * r_h;
  set.resize(static_cast<std::size_t>(phi * domain.volume_um3() / v_dp));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < set.size(); ++i) {
    for (int k = 0; k < 3; ++k) set.x[i][k] = u(rng) * domain.length_um[k];
    set.v[i] = Vec3(u(rng), u(rng), u(rng)) - Vec3::Constant(0.5);
  }
  w.points.push_back(std::move(set));
  return w;
}

// The forces pair by pair over all pairs, straight from the functors.
std::vector<Vec3> reference_forces(const World& w, const ParticleParams& p) {
  const PointSet& s = w.points[0];
  std::vector<Vec3> f(s.size(), Vec3::Zero());
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const Vec3 r = w.domain.separation(s.x[i], s.x[j]);
      const double d = r.norm();
      const Vec3 r_hat = r / d;
      Vec3 fij = std::visit([&](const auto& c) { return Vec3(c.force_nN(d) * r_hat); },
                            p.pair.conservative);
      if (p.pair.dpd.active()) fij += p.pair.dpd.force_nN(r_hat, d, s.v[i] - s.v[j]);
      f[i] += fij;
      f[j] -= fij;
    }
  if (p.wall) {
    const SoftSphere wall(*p.wall);
    for (std::size_t i = 0; i < s.size(); ++i)
      for (int k = 0; k < 3; ++k)
        if (!w.domain.periodic[k])
          f[i][k] += wall.force_nN(s.x[i][k]) - wall.force_nN(w.domain.length_um[k] - s.x[i][k]);
  }
  return f;
}

double max_norm(const std::vector<Vec3>& f) {
  double m = 0.0;
  for (const Vec3& v : f) m = std::max(m, v.norm());
  return m;
}

void expect_forces_near(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
  ASSERT_EQ(got.size(), want.size());
  const double scale = max_norm(want);
  ASSERT_GT(scale, 0.0);
  for (std::size_t i = 0; i < got.size(); ++i)
    ASSERT_LT((got[i] - want[i]).norm(), 1e-12 * scale) << "point " << i;
}

struct Case {
  const char* conservative;
  double gamma_dpd;
  std::array<bool, 3> periodic;
  Vec3 box_um = Vec3(2.0, 2.4, 1.6);
  double r_h_um = 0.2;
};

class EffectAgainstReference : public ::testing::TestWithParam<Case> {};

TEST_P(EffectAgainstReference, AddsThePairAndWallForces) {
  const Case c = GetParam();
  World w = suspension(Domain{c.box_um, c.periodic}, 0.5, c.r_h_um, 3);
  const ParticleParams p = paper_particles(c.r_h_um, c.gamma_dpd, c.conservative);
  ParticleEffect effect(0, p);
  effect.add_forces(w);
  expect_forces_near(w.points[0].f, reference_forces(w, p));
  EXPECT_GT(effect.last_pairs().pairs, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Forces, EffectAgainstReference,
    ::testing::Values(Case{"soft_sphere", 3.0, {true, true, true}},
                      Case{"soft_sphere", 1.5, {true, false, false}},
                      Case{"hat", 3.0, {false, true, false}}, Case{"hat", 0.0, {true, true, true}},
                      Case{"none", 3.0, {false, false, false}},
                      Case{"soft_sphere", 0.0, {true, true, false}},
                      // Several chunks, partners wrapping around the periodic axes.
                      Case{"soft_sphere", 3.0, {true, true, true}, Vec3::Constant(21.0), 0.5},
                      Case{"hat", 3.0, {true, false, true}, Vec3(15.0, 30.0, 20.0), 0.5}));

TEST(ParticleEffect, NetForceIsZeroToRoundOff) {
  World w = suspension(Domain{Vec3::Constant(21.0), {true, true, true}}, 0.5, 0.5, 4);
  ASSERT_GT(w.points[0].size(), 8192u);  // several chunks
  ParticleEffect effect(0, paper_particles(0.5, 3.0, "soft_sphere"));
  effect.add_forces(w);
  Vec3 net = Vec3::Zero();
  double total = 0.0;
  for (const Vec3& f : w.points[0].f) {
    net += f;
    total += f.norm();
  }
  EXPECT_LT(net.norm(), 1e-14 * total);
}

TEST(ParticleEffect, SameBitsOnAnyThreadCount) {
  World w = suspension(Domain{Vec3::Constant(21.0), {true, false, true}}, 0.5, 0.5, 5);
  ASSERT_GT(w.points[0].size(), 8192u);  // several chunks
  const auto forces_with = [&](int threads) {
    World copy = w;
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    ParticleEffect effect(0, paper_particles(0.5, 3.0, "soft_sphere"));
    effect.add_forces(copy);
    omp_set_num_threads(before);
    return copy.points[0].f;
  };
  EXPECT_EQ(forces_with(1), forces_with(3));
}

TEST(ParticleEffect, RigidMotionLeavesTheForcesUnchanged) {
  const Domain box{Vec3::Constant(2.0), {true, true, true}};
  World w = suspension(box, 0.5, 0.2, 6);
  World moved = w;
  for (std::size_t i = 0; i < w.points[0].size(); ++i) {
    moved.points[0].x[i] += Vec3(0.37, -1.1, 5.3);
    moved.points[0].v[i] += Vec3(0.2, 0.1, -0.3);
  }
  const ParticleParams p = paper_particles(0.2, 3.0, "soft_sphere");
  ParticleEffect(0, p).add_forces(w);
  ParticleEffect(0, p).add_forces(moved);
  expect_forces_near(moved.points[0].f, w.points[0].f);
}

World two_points(const Vec3& a, const Vec3& b) {
  World w;
  w.domain = Domain{Vec3::Constant(2.0), {true, true, true}};
  PointSet s;
  s.resize(2);
  s.x = {a, b};
  w.points.push_back(s);
  return w;
}

TEST(ParticleEffect, CoincidentPointsGetFiniteOppositeForces) {
  World w = two_points(Vec3(1, 1, 1), Vec3(1, 1, 1));
  ParticleEffect effect(0, paper_particles(0.2, 3.0, "soft_sphere"));
  effect.add_forces(w);
  const auto& f = w.points[0].f;
  ASSERT_TRUE(f[0].allFinite());
  EXPECT_GT(std::abs(f[0].x()), 0.0);
  EXPECT_EQ(f[0].y(), 0.0);
  EXPECT_EQ(f[0] + f[1], Vec3::Zero());
  EXPECT_NE(effect.health(w).find("closer than 0.1 r_h"), std::string::npos) << effect.health(w);
}

TEST(ParticleEffect, FixedPointsTakePartButDoNotMove) {
  Scene scene;
  scene.world = two_points(Vec3(1, 1, 1), Vec3(1.3, 1, 1));
  scene.world.points[0].fixed = {1, 0};
  scene.add(std::make_unique<ParticleEffect>(0, paper_particles(0.2, 3.0, "soft_sphere")));
  scene.run(20);
  EXPECT_EQ(scene.world.points[0].x[0], Vec3(1, 1, 1));
  EXPECT_GT(scene.world.points[0].x[1].x(), 1.3);  // pushed away by the fixed one
}

TEST(ParticleEffect, WallsPushIntoTheBoxLikeAMirrorImage) {
  World w = two_points(Vec3(1, 0.15, 0.5), Vec3(1, 1, 1.95));
  w.domain.periodic = {true, false, false};
  ParticleParams p = paper_particles(0.2, 0.0, "soft_sphere");
  ParticleEffect effect(0, p);
  effect.add_forces(w);
  const SoftSphere pair = SoftSphere::paper(0.2);
  EXPECT_NEAR(w.points[0].f[0].y(), pair.force_nN(0.3), 1e-15);  // mirror image at 2 d
  EXPECT_EQ(w.points[0].f[0].z(), 0.0);                          // 0.5 from the face: beyond r_h
  EXPECT_NEAR(w.points[0].f[1].z(), -pair.force_nN(0.1), 1e-15);
  EXPECT_EQ(w.points[0].f[0].x(), 0.0);  // periodic axis: no wall
  EXPECT_TRUE(effect.health(w).empty()) << effect.health(w);
}

TEST(ParticleEffect, TimeStepBoundFollowsFrictionAndStiffness) {
  World w = two_points(Vec3(1, 1, 1), Vec3(1.3, 1, 1));
  w.points[0].resize(3);
  w.points[0].x[2] = Vec3(0.7, 1, 1);  // point 0 has two partners within 2 r_h
  w.points[0].mass_pg = 2.0;
  const ParticleEffect effect(0, paper_particles(0.2, 3.0, "soft_sphere"));
  EXPECT_DOUBLE_EQ(effect.dt_bound_us(w), 2.0 / (3.0 * 2));
  const ParticleEffect conservative_only(0, paper_particles(0.2, 0.0, "hat"));
  EXPECT_DOUBLE_EQ(conservative_only.dt_bound_us(w), 2.0 * std::sqrt(2.0 / (2 * 2 * 0.6 / 0.4)));
}

TEST(ParticleEffect, HealthNamesNonFiniteValues) {
  World w = two_points(Vec3(1, 1, 1), Vec3(1.3, 1, 1));
  ParticleEffect effect(0, paper_particles(0.2, 3.0, "soft_sphere"));
  effect.add_forces(w);
  EXPECT_TRUE(effect.health(w).empty());
  w.points[0].v[1].x() = std::nan("");
  EXPECT_EQ(effect.health(w), "1 DPs with non-finite velocity");
}

TEST(ParticleEffect, AnEmptySetIsFine) {
  World w = two_points(Vec3(1, 1, 1), Vec3(1.3, 1, 1));
  w.points[0].resize(0);
  ParticleEffect effect(0, paper_particles(0.2, 3.0, "soft_sphere"));
  effect.add_forces(w);
  EXPECT_EQ(effect.last_pairs().pairs, 0u);
  EXPECT_TRUE(effect.health(w).empty());
  EXPECT_GT(effect.dt_bound_us(w), 0.0);
}

TEST(ParticleEffect, RejectsAWorldItCannotActOn) {
  World w = two_points(Vec3(1, 1, 1), Vec3(1.3, 1, 1));
  ParticleEffect wide(0, paper_particles(1.2, 3.0, "soft_sphere"));  // cutoff 2.4 > L / 2
  EXPECT_THROW(wide.add_forces(w), std::invalid_argument);
  ParticleEffect elsewhere(1, paper_particles(0.2, 3.0, "soft_sphere"));
  EXPECT_THROW((void)elsewhere.dt_bound_us(w), std::invalid_argument);
}

}  // namespace
}  // namespace cytosol::particles
