#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "solver/particles/conservative.hpp"
#include "solver/particles/dpd.hpp"

namespace cytosol::particles {
namespace {

// Central difference of U, for F = -dU/dd.
template <class F>
double minus_dU(const F& f, double d, double h) {
  return -(f.energy_nN_um(d + h) - f.energy_nN_um(d - h)) / (2.0 * h);
}

TEST(SoftSphere, MatchesTheFormulaOfTableA3) {
  const SoftSphere s = SoftSphere::paper(0.2);
  EXPECT_EQ(s.cutoff_um(), 0.4);
  for (double d : {0.05, 0.1, 0.2, 0.3, 0.399}) {
    EXPECT_NEAR(s.force_nN(d), 0.00032 * 1.5 / std::pow(d, 2.5), 1e-14 * s.force_nN(d));
    EXPECT_NEAR(s.energy_nN_um(d), 0.00032 / std::pow(d, 1.5), 1e-14 * s.energy_nN_um(d));
  }
  EXPECT_NEAR(s.force_nN(0.4 - 1e-12), 0.00048 / std::pow(0.4, 2.5), 1e-12);
}

TEST(SoftSphere, StrictCutoffWithNothingBeyond) {
  const SoftSphere s = SoftSphere::paper(0.2);
  EXPECT_GT(s.force_nN(std::nextafter(0.4, 0.0)), 0.0);
  EXPECT_EQ(s.force_nN(0.4), 0.0);
  EXPECT_EQ(s.energy_nN_um(0.4), 0.0);
  EXPECT_EQ(s.force_nN(1.0), 0.0);
}

TEST(SoftSphere, ForceIsMinusTheDerivativeOfItsEnergy) {
  const SoftSphere s({.a = 0.02, .n = 1.5, .cutoff_um = 0.6});
  for (double d : {0.05, 0.1, 0.25, 0.5, 0.59}) {
    const double h = 1e-5 * d;
    EXPECT_NEAR(s.force_nN(d), minus_dU(s, d, h), 1e-7 * s.force_nN(d)) << "d = " << d;
  }
}

TEST(SoftSphere, StiffnessIsMinusTheDerivativeOfItsForce) {
  const SoftSphere s = SoftSphere::paper(0.5);
  const double d = 0.7, h = 1e-6;
  EXPECT_NEAR(s.stiffness_nN_per_um(d), -(s.force_nN(d + h) - s.force_nN(d - h)) / (2 * h),
              1e-7 * s.stiffness_nN_per_um(d));
}

TEST(Hat, MatchesTheFormulaOfTableA3) {
  const Hat h = Hat::paper(0.2);
  EXPECT_DOUBLE_EQ(h.force_nN(0.0), 0.6);
  EXPECT_DOUBLE_EQ(h.force_nN(0.2), 0.3);
  EXPECT_DOUBLE_EQ(h.force_nN(0.1), 0.6 * (1.0 - 0.1 / 0.4));
  EXPECT_EQ(h.force_nN(0.4), 0.0);
  EXPECT_EQ(h.force_nN(0.5), 0.0);
  EXPECT_DOUBLE_EQ(h.energy_nN_um(0.0), 0.6 * 0.4 / 2.0);
  EXPECT_EQ(h.energy_nN_um(0.4), 0.0);
}

TEST(Hat, ForceIsMinusTheDerivativeOfItsEnergy) {
  const Hat h({.F_max = 0.3, .cutoff_um = 1.0});
  for (double d : {0.01, 0.2, 0.5, 0.9, 0.999}) {
    EXPECT_NEAR(h.force_nN(d), minus_dU(h, d, 1e-6 * d), 1e-8) << "d = " << d;
    EXPECT_DOUBLE_EQ(h.stiffness_nN_per_um(d), 0.3);
  }
}

TEST(Conservative, PaperForcesByName) {
  EXPECT_EQ(name_of(paper_conservative("soft_sphere", 0.3)), "soft_sphere");
  EXPECT_EQ(cutoff_um(paper_conservative("hat", 0.3)), 0.6);
  EXPECT_TRUE(is_none(paper_conservative("none", 0.3)));
  try {
    paper_conservative("lennard_jones", 0.3);
    FAIL() << "accepted an unknown force";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("soft_sphere hat"), std::string::npos) << e.what();
  }
}

TEST(Conservative, RejectsImpossibleParameters) {
  EXPECT_THROW(SoftSphere({.a = -1.0}), std::invalid_argument);
  EXPECT_THROW(SoftSphere({.n = 0.0}), std::invalid_argument);
  EXPECT_THROW(SoftSphere({.cutoff_um = 0.0}), std::invalid_argument);
  EXPECT_THROW(Hat({.F_max = -0.1}), std::invalid_argument);
  EXPECT_THROW(DpdDissipative({.gamma_par = -1.0}), std::invalid_argument);
  EXPECT_THROW(DpdDissipative({.cutoff_um = std::nan("")}), std::invalid_argument);
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  const Vec3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

TEST(Dpd, MatchesTheFormulaWithParallelAndPerpendicularParts) {
  const DpdDissipative dpd({.gamma_par = 1.5, .gamma_perp = 4.0, .cutoff_um = 0.4});
  const Vec3 r_hat = Vec3(1, 2, 2) / 3.0;
  const Vec3 v12(0.3, -0.1, 0.7);
  const Vec3 par = r_hat.dot(v12) * r_hat;
  const Vec3 expected = -1.5 * par - 4.0 * (v12 - par);
  EXPECT_LT((dpd.force_nN(r_hat, 0.39, v12) - expected).norm(), 1e-15);
  EXPECT_EQ(dpd.force_nN(r_hat, 0.4, v12), Vec3::Zero());
}

TEST(Dpd, VanishesForEqualVelocities) {
  const DpdDissipative dpd({.gamma_par = 3.0, .gamma_perp = 3.0, .cutoff_um = 0.4});
  std::mt19937_64 rng(1);
  for (int t = 0; t < 20; ++t) {
    const Vec3 v = random_unit(rng) * 0.01;
    EXPECT_EQ(dpd.force_nN(random_unit(rng), 0.2, v - v), Vec3::Zero());
  }
}

TEST(Dpd, ConservesMomentumAndDissipates) {
  const DpdDissipative dpd({.gamma_par = 3.0, .gamma_perp = 1.0, .cutoff_um = 0.4});
  std::mt19937_64 rng(2);
  for (int t = 0; t < 50; ++t) {
    const Vec3 x1 = random_unit(rng) * 0.1, x2 = random_unit(rng) * 0.1;
    const Vec3 v1 = random_unit(rng), v2 = random_unit(rng);
    const double d = (x1 - x2).norm();
    const Vec3 f1 = dpd.force_nN((x1 - x2) / d, d, v1 - v2);
    const Vec3 f2 = dpd.force_nN((x2 - x1) / d, d, v2 - v1);
    EXPECT_EQ(f1 + f2, Vec3::Zero());  // F_2 = -F_1 to the bit
    EXPECT_LE(f1.dot(v1) + f2.dot(v2), 0.0);
  }
}

TEST(Dpd, ZeroGammaIsInactive) {
  EXPECT_FALSE(DpdDissipative({.gamma_par = 0.0, .gamma_perp = 0.0}).active());
  EXPECT_TRUE(DpdDissipative({.gamma_par = 0.0, .gamma_perp = 1.0}).active());
}

}  // namespace
}  // namespace cytosol::particles
