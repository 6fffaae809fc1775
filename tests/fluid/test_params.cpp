#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "solver/fluid/fluid.hpp"

using cytosol::FluidParams;
using cytosol::make_fluid;

namespace {

std::string rejection(const FluidParams& p) {
  try {
    make_fluid(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(FluidParams, RejectsTauAtOrBelowHalf) {
  for (double tau : {0.5, 0.3, -1.0}) {
    FluidParams p;
    p.tau = tau;
    const std::string msg = rejection(p);
    EXPECT_NE(msg.find("tau"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.5"), std::string::npos) << msg;
  }
}

TEST(FluidParams, RejectsEmptyBoxAndBadMagic) {
  FluidParams p;
  p.n = {4, 0, 4};
  EXPECT_NE(rejection(p).find("n[1]"), std::string::npos);
  p = FluidParams{};
  p.magic = 0.0;
  EXPECT_NE(rejection(p).find("magic"), std::string::npos);
}

TEST(FluidParams, RejectsWallMovingThroughItsPlane) {
  FluidParams p;
  p.walls[2].present = true;
  p.walls[2].u_high = {0.01, 0.0, 0.001};
  EXPECT_NE(rejection(p).find("plane"), std::string::npos);
  p.walls[2].u_high = {0.01, 0.0, 0.0};
  EXPECT_EQ(rejection(p), "accepted");
}

}  // namespace
