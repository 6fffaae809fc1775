#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "solver/mesh/atan2_octant.hpp"

namespace cytosol {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon();

TEST(Atan2Octant, TableIsAtanOfEighths) {
  for (int k = 0; k < 9; ++k) EXPECT_EQ(kAtanEighths[k], std::atan(0.125 * k)) << k;
}

// Within the octant |y| <= x, where the table and series work, and at its edges and inside
// the nearest-eighth cuts.
TEST(Atan2Octant, MatchesStdAtan2ToTwoUlpInTheOctant) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> t(-1.0, 1.0), scale(-20.0, 20.0);
  for (int i = 0; i < 200000; ++i) {
    const double x = std::exp(scale(rng)), y = t(rng) * x;
    const double want = std::atan2(y, x);
    ASSERT_NEAR(atan2_octant(y, x), want, 2 * kUlp * std::abs(want)) << y << " " << x;
  }
  for (int k = 0; k <= 16; ++k)
    for (double y : {k / 16.0, std::nextafter(k / 16.0, 0.0), -k / 16.0}) {
      const double want = std::atan2(y, 1.0);
      EXPECT_NEAR(atan2_octant(y, 1.0), want, 2 * kUlp * std::abs(want)) << y;
    }
}

TEST(Atan2Octant, IsStdAtan2OutsideTheOctantAndKeepsTheSignOfZero) {
  for (double y : {1.5, -3.0, 1.0, 0.0, -0.0})
    for (double x : {1.0, -1.0, 0.0, -0.0, 0.5}) {
      if (x > 0.0 && std::abs(y) <= x) continue;
      EXPECT_EQ(atan2_octant(y, x), std::atan2(y, x)) << y << " " << x;
    }
  EXPECT_EQ(atan2_octant(0.0, 2.0), 0.0);
  EXPECT_TRUE(std::signbit(atan2_octant(-0.0, 2.0)));
  EXPECT_TRUE(std::isnan(atan2_octant(std::nan(""), 1.0)));
  EXPECT_EQ(atan2_octant(1.0, 1.0), std::numbers::pi / 4);
}

}  // namespace
}  // namespace cytosol
