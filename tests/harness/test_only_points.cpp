// `cytosol run --only key=value --label NAME` (harness/runner.hpp): the tier's points that
// match, and nothing that could replace the whole tier's result.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "harness/runner.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

namespace fs = std::filesystem;

const std::string kSource = CYTOSOL_SOURCE_DIR;

class OnlyPoints : public ScratchDir {
 protected:
  // Runs phi_overlap's quick tier (six cube points, seconds) with `only` and `label`.
  int run(const json& only, const std::string& label) const {
    RunOptions o;
    o.out_dir = dir.string();
    o.only = only;
    o.label = label;
    o.progress = false;
    return run_case(kSource + "/cases/phi_overlap.json", kSource + "/reference", o);
  }
  json result(const std::string& name) const {
    std::ifstream in(dir / name);
    return json::parse(in);
  }
};

TEST_F(OnlyPoints, RunsJustTheMatchingPointAsTheWholeTierRunsIt) {
  ASSERT_EQ(run(json::object(), ""), 0);
  ASSERT_EQ(run({{"boundaries", "yz"}, {"phi", 0.524}}, "one"), 0);
  const json one = result("phi_overlap.quick.one.json");
  ASSERT_EQ(one["points"].size(), 1u);
  EXPECT_EQ(one["only"], json({{"boundaries", "yz"}, {"phi", 0.524}}));
  const json& p = one["points"][0];
  EXPECT_EQ(p["parameters"]["boundaries"], "yz");
  EXPECT_EQ(p["parameters"]["phi"], 0.524);
  const json whole = result("phi_overlap.quick.json")["points"];
  const auto same = std::find_if(whole.begin(), whole.end(),
                                 [&](const json& q) { return q["parameters"] == p["parameters"]; });
  ASSERT_NE(same, whole.end());
  EXPECT_EQ((*same)["measured"].dump(), p["measured"].dump());
}

TEST_F(OnlyPoints, IsRefusedWithoutALabelAnUnknownKeyOrNoMatchingPoint) {
  EXPECT_EQ(run({{"phi", 0.524}}, ""), 2);
  EXPECT_EQ(run({{"no_such_key", 1}}, "x"), 2);
  EXPECT_EQ(run({{"phi", 0.9}}, "x"), 2);
  EXPECT_TRUE(fs::is_empty(dir));  // nothing written
}

}  // namespace
}  // namespace cytosol::harness
