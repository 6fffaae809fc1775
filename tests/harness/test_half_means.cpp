#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "harness/measure/block_mean.hpp"

namespace cytosol::harness {
namespace {

TEST(HalfMeans, SeesADriftThatTheMeanHides) {
  const auto [first, second] = half_means({1.0, 1.0, 3.0, 3.0});
  EXPECT_DOUBLE_EQ(first, 1.0);
  EXPECT_DOUBLE_EQ(second, 3.0);
}

TEST(HalfMeans, PutsTheMiddleSampleOfAnOddCountInTheSecondHalf) {
  const auto [first, second] = half_means({2.0, 4.0, 6.0});
  EXPECT_DOUBLE_EQ(first, 2.0);
  EXPECT_DOUBLE_EQ(second, 5.0);
}

TEST(HalfMeans, RefusesFewerThanTwoSamples) {
  EXPECT_THROW(half_means({1.0}), std::invalid_argument);
  EXPECT_THROW(half_means({}), std::invalid_argument);
}

}  // namespace
}  // namespace cytosol::harness
