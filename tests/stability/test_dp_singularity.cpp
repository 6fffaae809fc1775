// Random DP seedings with exactly and nearly coincident particles under the soft sphere,
// whose force a n / d^(n+1) diverges at d = 0. The relaxation (Section 4) stays finite and
// separates them; a dynamic run either stays finite or the watchdog stops it naming the
// particles and the close pairs.
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "solver/particles/measures.hpp"
#include "solver/particles/particle_effect.hpp"
#include "solver/particles/seeding.hpp"
#include "tests/stability/stability_support.hpp"

namespace cytosol::stability {
namespace {

constexpr double kR_h = 0.2;

Domain box() {
  Domain b;
  b.length_um = Vec3::Constant(2.0);
  return b;
}

// A uniform seeding at phi = 0.2 in which DP 2k + 1 is put onto DP 2k at distance gap_um
// (0: exactly coincident) for the first `pairs` pairs.
std::vector<Vec3> coincident_seeding(double gap_um, int pairs, std::uint64_t seed) {
  const Domain b = box();
  auto x = particles::seed_uniform(b, particles::particle_count(0.2, b.volume_um3(), kR_h), seed);
  for (int k = 0; k < pairs; ++k) x[2 * k + 1] = x[2 * k] + gap_um * Vec3(1, 2, 2).normalized();
  return x;
}

bool all_finite(const std::vector<Vec3>& x) {
  return std::all_of(x.begin(), x.end(), [](const Vec3& p) { return p.allFinite(); });
}

class Singularity : public ::testing::TestWithParam<double> {};

TEST_P(Singularity, RelaxationStaysFiniteAndSeparatesThePairs) {
  const double gap = GetParam();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    auto x = coincident_seeding(gap, 5, seed);
    const auto r = particles::relax(box(), x, particles::paper_relaxation(kR_h));
    ASSERT_TRUE(all_finite(x)) << "gap " << gap << " seed " << seed;
    ASSERT_TRUE(std::isfinite(r.max_force_nN));
    // phi = 0.2 is far from jamming: relaxed, no pair is left inside 2 r_h (Table 3's
    // d_min >= 2 r_h at low phi), so the coincident pairs were pushed apart.
    EXPECT_TRUE(r.converged) << "gap " << gap << " seed " << seed << " |F| " << r.max_force_nN;
    const auto o = particles::measure_overlap(box(), x, kR_h);
    EXPECT_GE(o.d_min_um, 2 * kR_h * (1 - 1e-9)) << "gap " << gap << " seed " << seed;
  }
  std::cout << "[hard case] relaxation with 5 pairs at gap " << gap
            << " um: finite, converged, d_min >= 2 r_h\n";
}

// The same seedings run dynamically with DPD (m = 0.01 pg) at half the time step bound the
// scene is built with: the first forces are huge, the step capped by nothing but the watchdog.
TEST_P(Singularity, DynamicsStayFiniteOrStopNamingTheCloseParticles) {
  Scene s;
  s.world.domain = box();
  s.world.points.push_back(resting_points("dps", coincident_seeding(GetParam(), 5, 1), 0.01));
  s.add(std::make_unique<particles::ParticleEffect>(
      0, particles::paper_particles(kR_h, 10.0, "soft_sphere")));
  s.world.dt_us = 0.5 * s.dt_bound().dt_us;
  s.check_time_step();
  const Outcome o = run_guarded(s, 2000, 1);
  std::ostringstream what;
  what << "DP dynamics, 5 pairs at gap " << GetParam() << " um, dt " << s.world.dt_us << " us";
  record(what.str(), o);
  if (o.unstable)
    expect_clear_message(o, "particles", "DP pairs closer than");
  else
    EXPECT_TRUE(all_finite(s.world.points[0].x) && all_finite(s.world.points[0].v));
}

INSTANTIATE_TEST_SUITE_P(Gaps, Singularity, ::testing::Values(0.0, 1e-12, 1e-9, 1e-6, 1e-3));

}  // namespace
}  // namespace cytosol::stability
