#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "harness/progress.hpp"

namespace cytosol::harness {
namespace {

using std::chrono::seconds;

// A point resumed from a checkpoint at step 30,000 of 40,000 that then runs 10 steps
// a second: the rate and the time left count the steps this process ran.
TEST(Progress, AResumedRunCountsOnlyTheStepsItRan) {
  Progress progress("resumed");
  progress.begin(40000);
  const Progress::Clock::time_point t0{};
  testing::internal::CaptureStderr();
  progress.update(30000, t0);
  progress.update(30100, t0 + seconds(10));
  const std::string line = testing::internal::GetCapturedStderr();
  EXPECT_NE(line.find("step 30100/40000, 10 steps/s, 990 s left"), std::string::npos) << line;
}

TEST(Progress, StaysQuietForItsFirstSeconds) {
  Progress progress("short");
  progress.begin(100);
  const Progress::Clock::time_point t0{};
  testing::internal::CaptureStderr();
  progress.update(1, t0);
  progress.update(50, t0 + seconds(1));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace cytosol::harness
