// odd_modes espresso42: the TRT that relaxes the odd moments fully each step (tau- = 1), as
// ESPResSo 4.2's default lattice does, i.e. magic = (tau+ - 1/2)(1 - 1/2); refused with BGK.
#include <gtest/gtest.h>

#include "harness/case_file.hpp"
#include "harness/protocols/fluid_setup.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::harness;

const std::string kSource = CYTOSOL_SOURCE_DIR;

FluidSetup setup(const json& overrides) {
  const References refs(kSource + "/reference");
  const Case c = load_case(kSource + "/cases/empty_channel_viscosity.json", refs);
  const Params p(resolve_points(c, "quick", overrides).at(0), c.effects);
  return fluid_setup(p, Vec3(4, 4, 4), {false, false, true});
}

TEST(OddModes, Espresso42RelaxesTheOddMomentsFullyEachStep) {
  const FluidSetup magic = setup({});
  EXPECT_DOUBLE_EQ(magic.params.magic, 3.0 / 16.0);
  for (double dt : {0.05, 0.2}) {
    const FluidSetup e = setup({{"odd_modes", "espresso42"}, {"dt_us", dt}});
    const double tau_minus = 0.5 + e.params.magic / (e.params.tau - 0.5);
    EXPECT_DOUBLE_EQ(tau_minus, 1.0) << "dt " << dt;
  }
  EXPECT_NEAR(setup({{"odd_modes", "espresso42"}}).params.magic, 0.5 * (0.68 - 0.5),
              1e-12);  // Table A1: tau 0.68
}

TEST(OddModes, IsATrtSetting) {
  EXPECT_THROW(setup({{"odd_modes", "espresso42"}, {"collision", "bgk"}}), BadInput);
}

}  // namespace
