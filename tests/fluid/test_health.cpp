// The watchdog names what ran away, its value and where.
#include <gtest/gtest.h>

#include <limits>

#include "tests/fluid/fluid_cases.hpp"

namespace {

using namespace cytosol;

FluidParams small() {
  FluidParams p;
  p.n = {4, 3, 5};
  return p;
}

TEST(Health, QuietFluidIsHealthy) {
  auto fluid = make_fluid(small());
  fluid->step();
  EXPECT_EQ(fluid->health(), "");
}

TEST(Health, ReportsMachNumberAndNode) {
  auto fluid = make_fluid(small());
  fluid->initialise_node(2, 1, 3, 1.0, Vec3(0.2, 0.0, 0.0));  // |u|/cs = 0.35
  const std::string msg = fluid->health();
  EXPECT_NE(msg.find("Mach"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.346"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(2, 1, 3)"), std::string::npos) << msg;
}

TEST(Health, ReportsNonFinitePopulations) {
  for (Precision precision : {Precision::f64, Precision::f32}) {
    FluidParams p = small();
    p.precision = precision;
    auto fluid = make_fluid(p);
    fluid->add_force(1, 2, 0, Vec3(std::numeric_limits<double>::infinity(), 0, 0));
    fluid->step();
    const std::string msg = fluid->health();
    EXPECT_NE(msg.find("non-finite population"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(1, 2, 0)"), std::string::npos) << msg;
  }
}

}  // namespace
