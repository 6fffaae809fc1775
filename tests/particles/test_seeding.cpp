#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "solver/particles/brute_force.hpp"
#include "solver/particles/seeding.hpp"

namespace cytosol::particles {
namespace {

const Domain kCube{Vec3::Constant(2.0), {true, true, true}};          // Table 3, no boundaries
const Domain kWalledCube{Vec3::Constant(2.0), {true, false, false}};  // boundaries in y and z

TEST(Seeding, ParticleCountFromVolumeFraction) {
  EXPECT_EQ(particle_count(0.45, 8.0, 0.2), 107u);  // 0.45 * 8 / (4/3 pi 0.008) = 107.4
  EXPECT_EQ(particle_count(0.5, 1.0e6, 0.5), 954930u);
  EXPECT_THROW(particle_count(1.2, 8.0, 0.2), std::invalid_argument);
  EXPECT_THROW(particle_count(0.5, 8.0, 0.0), std::invalid_argument);
}

TEST(Seeding, UniformInTheBoxAndReproducible) {
  const Domain box{Vec3(2.0, 3.0, 0.5), {true, false, true}};
  const auto a = seed_uniform(box, 1000, 42);
  EXPECT_EQ(a, seed_uniform(box, 1000, 42));
  EXPECT_NE(a, seed_uniform(box, 1000, 43));
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : a) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], 0.0);
      EXPECT_LT(p[k], box.length_um[k]);
    }
    mean += p / 1000.0;
  }
  EXPECT_LT((mean - box.length_um / 2).cwiseQuotient(box.length_um).norm(), 0.05);
}

TEST(Seeding, RelaxationOfCoincidentSeedsStaysFiniteAndReachesContact) {
  std::vector<Vec3> x = seed_uniform(kCube, particle_count(0.45, 8.0, 0.2), 7);
  x[1] = x[0];                               // exactly coincident
  x[2] = x[0] + Vec3(1e-13, 0.0, 0.0);       // nearly coincident
  x[3] = x[4] = x[5] = Vec3(1.0, 1.0, 1.0);  // three on one spot
  const RelaxResult r = relax(kCube, x, paper_relaxation(0.2));
  for (const Vec3& p : x) ASSERT_TRUE(p.allFinite());
  EXPECT_TRUE(r.converged) << r.iterations << " iterations, max force " << r.max_force_nN;
  const Overlap o = measure_overlap(kCube, x, 0.2);
  EXPECT_EQ(o.n_pairs, 0u);
  EXPECT_GE(o.d_min_um, 0.400);  // Table 3: 0.400 at phi = 0.461
  EXPECT_LT(o.d_min_um, 0.42);
}

TEST(Seeding, SameSeedSameResult) {
  const RelaxParams p = paper_relaxation(0.2);
  const Replication a = run_replication(kWalledCube, 0.45, p, 11);
  const Replication b = run_replication(kWalledCube, 0.45, p, 11);
  EXPECT_EQ(a.seeding.x, b.seeding.x);
  EXPECT_EQ(a.relax.iterations, b.relax.iterations);
  EXPECT_NE(a.seeding.x, run_replication(kWalledCube, 0.45, p, 12).seeding.x);
  EXPECT_EQ(a.seeding.seed, 11u);
  EXPECT_EQ(a.seeding.phi, 0.45);
}

TEST(Seeding, SameBitsOnAnyThreadCount) {
  const Domain box{Vec3::Constant(22.0), {true, false, true}};
  RelaxParams p = paper_relaxation(0.5);
  p.max_iterations = 5;
  const auto relaxed_with = [&](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    const Replication r = run_replication(box, 0.5, p, 4);
    omp_set_num_threads(before);
    return r.seeding.x;
  };
  const auto one = relaxed_with(1);
  ASSERT_GT(one.size(), 8192u);  // several chunks
  EXPECT_EQ(one, relaxed_with(2));
}

TEST(Seeding, WallsKeepTheRelaxedDpsInside) {
  const Replication r = run_replication(kWalledCube, 0.45, paper_relaxation(0.2), 3);
  EXPECT_TRUE(r.relax.converged);
  for (const Vec3& p : r.seeding.x)
    for (int k = 1; k < 3; ++k) {
      EXPECT_GE(p[k], 0.2 - 1e-9);  // the mirror wall's cutoff is r_h
      EXPECT_LE(p[k], 2.0 - 0.2 + 1e-9);
    }
}

TEST(Seeding, RelaxationStopsAtMaxIterations) {
  RelaxParams p = paper_relaxation(0.2);
  p.max_iterations = 5;
  std::vector<Vec3> x = seed_uniform(kCube, 200, 1);
  const RelaxResult r = relax(kCube, x, p);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 5);
  EXPECT_GT(r.max_force_nN, 0.0);
}

TEST(Seeding, PastItsPatienceARelaxationGoesOnWhileThePairsFall) {
  const auto relaxed = [](const RelaxParams& p) {
    std::vector<Vec3> x = seed_uniform(kCube, 107, 1);
    return relax(kCube, x, p);
  };
  RelaxParams p = paper_relaxation(0.2);
  const RelaxResult whole = relaxed(p);
  ASSERT_TRUE(whole.converged);
  p.patience_iterations = whole.iterations / 4;  // well before the pairs are gone
  p.progress_window = whole.iterations / 8;
  const RelaxResult r = relaxed(p);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, whole.iterations);
}

TEST(Seeding, AJammedRelaxationStopsWhenItsPairsLevelOff) {
  RelaxParams p = paper_relaxation(0.2);
  p.patience_iterations = 2000;
  p.progress_window = 1000;
  std::vector<Vec3> x =
      seed_uniform(kWalledCube, particle_count(0.6, kWalledCube.volume_um3(), 0.2), 1);
  const RelaxResult r = relax(kWalledCube, x, p);
  EXPECT_FALSE(r.converged);
  EXPECT_GE(r.iterations, p.patience_iterations);
  EXPECT_LT(r.iterations, p.max_iterations);
  EXPECT_EQ(r.iterations % p.progress_window, 0);
  EXPECT_GT(measure_overlap(kWalledCube, x, 0.2).n_pairs, 0u);
}

TEST(Measures, OverlapMatchesBruteForce) {
  for (const Domain& box : {kCube, kWalledCube, Domain{Vec3(9, 9, 9), {false, false, false}}})
    for (std::size_t n : {2u, 30u, 300u}) {
      const auto x = seed_uniform(box, n, n);
      const Overlap got = measure_overlap(box, x, 0.2);
      const Overlap want = brute_force_overlap(box, x, 0.2);
      EXPECT_EQ(got.n_pairs, want.n_pairs);
      EXPECT_NEAR(got.d_min_um, want.d_min_um, 1e-14);
    }
  EXPECT_TRUE(std::isinf(measure_overlap(kCube, seed_uniform(kCube, 1, 1), 0.2).d_min_um));
}

}  // namespace
}  // namespace cytosol::particles
