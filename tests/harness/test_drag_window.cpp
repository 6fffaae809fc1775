// drag_in_suspension refuses an averaging window too short for its blocks before it runs
// anything: it used to run the empty box for minutes, then fail in the block mean.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "harness/runner.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

using DragWindow = ScratchDir;

TEST_F(DragWindow, TooFewSamplesForTheBlocksIsBadInputNamingTheKeys) {
  const std::string source = CYTOSOL_SOURCE_DIR;
  RunOptions o;
  o.out_dir = dir.string();
  o.overrides = {{"average_steps", 900}, {"sample_every", 100}, {"blocks", 10}};
  o.progress = false;
  std::ostringstream err;
  std::streambuf* const was = std::cerr.rdbuf(err.rdbuf());
  const int code = run_case(source + "/cases/drag_in_suspension.json", source + "/reference", o);
  std::cerr.rdbuf(was);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.str().find("average_steps / sample_every leaves 9 samples in the window, fewer "
                           "than blocks = 10"),
            std::string::npos)
      << err.str();
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace cytosol::harness
