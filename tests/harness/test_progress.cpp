#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "harness/progress.hpp"

namespace cytosol::harness {
namespace {

// What a stage of `total` steps prints for updates at (step, seconds) on a given clock.
std::string printed(std::int64_t total, const std::vector<std::pair<std::int64_t, int>>& updates) {
  Progress progress("stage");
  progress.begin(total);
  const Progress::Clock::time_point t0{};
  testing::internal::CaptureStderr();
  for (const auto& [step, s] : updates) progress.update(step, t0 + std::chrono::seconds(s));
  return testing::internal::GetCapturedStderr();
}

// A point resumed from a checkpoint at step 30,000 of 40,000 that then runs 10 steps
// a second: the rate and the time left count the steps this process ran.
TEST(Progress, AResumedRunCountsOnlyTheStepsItRan) {
  const std::string line = printed(40000, {{30000, 0}, {30100, 10}});
  EXPECT_NE(line.find("step 30100/40000, 10 steps/s, 990 s left"), std::string::npos) << line;
}

TEST(Progress, StaysQuietForItsFirstSeconds) { EXPECT_EQ(printed(100, {{1, 0}, {50, 1}}), ""); }

}  // namespace
}  // namespace cytosol::harness
