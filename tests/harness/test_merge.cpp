// `cytosol merge` (harness/merge.hpp): the points of a tier run apart, with --only and a label
// each, merge into the file a direct run of the tier writes; a point that never ran is listed
// and makes the result ERROR; parts that disagree are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "harness/merge.hpp"
#include "harness/runner.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

namespace fs = std::filesystem;

const std::string kSource = CYTOSOL_SOURCE_DIR;

class Merge : public ScratchDir {
 protected:
  // phi_overlap's quick tier: six cube points, three with walls ("yz"), seconds.
  int run(const fs::path& out, const json& only, const std::string& label,
          const json& set = json::object()) const {
    RunOptions o;
    o.out_dir = out.string();
    o.only = only;
    o.label = label;
    o.overrides = set;
    o.progress = false;
    return run_case(kSource + "/cases/phi_overlap.json", kSource + "/reference", o);
  }
  int merge(const fs::path& out) const {
    return merge_results((dir / "parts").string(), out.string(), kSource + "/cases",
                         kSource + "/reference");
  }
  static json read(const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
  }
};

TEST_F(Merge, PartsGiveTheDirectRunsPointsChecksAndStatus) {
  const int direct = run(dir / "direct", json::object(), "");
  ASSERT_LE(direct, 1);
  ASSERT_EQ(run(dir / "parts", {{"boundaries", "yz"}}, "walls"), direct);
  ASSERT_LE(run(dir / "parts", {{"boundaries", "none"}}, "cube"), 1);
  EXPECT_EQ(merge(dir / "merged.json"), direct);
  const json m = read(dir / "merged.json"), d = read(dir / "direct" / "phi_overlap.quick.json");
  ASSERT_EQ(m["points"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(m["points"][i]["parameters"], d["points"][i]["parameters"]) << i;  // the tier's order
    EXPECT_EQ(m["points"][i]["measured"].dump(), d["points"][i]["measured"].dump()) << i;
  }
  ASSERT_EQ(m["checks"].size(), d["checks"].size());
  for (std::size_t i = 0; i < m["checks"].size(); ++i) {
    EXPECT_EQ(m["checks"][i]["status"], d["checks"][i]["status"]) << m["checks"][i]["name"];
    EXPECT_EQ(m["checks"][i]["measured"], d["checks"][i]["measured"]) << m["checks"][i]["name"];
  }
  EXPECT_EQ(m["status"], d["status"]);
  EXPECT_EQ(m.value("summary", json()), d.value("summary", json()));
  EXPECT_FALSE(m.contains("missing"));
  EXPECT_FALSE(m.contains("only"));
  EXPECT_EQ(m["merged_from"],
            json({"phi_overlap.quick.cube.json", "phi_overlap.quick.walls.json"}));
}

TEST_F(Merge, APointThatNeverRanIsListedAndItsChecksAreErrors) {
  ASSERT_LE(run(dir / "parts", {{"boundaries", "none"}}, "cube"), 1);
  EXPECT_EQ(merge(dir / "out"), 3);
  const json m = read(dir / "out" / "phi_overlap.quick.json");
  EXPECT_EQ(m["status"], "ERROR");
  EXPECT_EQ(m["points"].size(), 3u);
  ASSERT_EQ(m["missing"].size(), 3u);
  for (const auto& miss : m["missing"]) {
    EXPECT_EQ(miss["parameters"]["boundaries"], "yz");
    EXPECT_EQ(miss["why"].get<std::string>().rfind("never ran", 0), 0u) << miss["why"];
  }
  bool an_error = false;
  for (const auto& k : m["checks"])
    if (k.contains("at") && k["at"].value("boundaries", "") == "yz") {
      EXPECT_EQ(k["status"], "ERROR") << k["name"];
      an_error = true;
    }
  EXPECT_TRUE(an_error) << "phi_overlap checks the walled points";
}

TEST_F(Merge, RefusesPartsOfDifferentOverridesAFolderWithoutPartsAndAFileForTwoCases) {
  EXPECT_EQ(merge(dir / "x.json"), 2);  // no parts folder
  fs::create_directories(dir / "parts");
  EXPECT_EQ(merge(dir / "x.json"), 2);  // no parts in it
  ASSERT_LE(run(dir / "parts", {{"boundaries", "none"}}, "cube"), 1);
  ASSERT_LE(run(dir / "parts", {{"boundaries", "yz"}}, "walls", {{"seed", 2}}), 1);
  EXPECT_EQ(merge(dir / "x.json"), 2);
  EXPECT_FALSE(fs::exists(dir / "x.json"));  // written whole or not at all
}

}  // namespace
}  // namespace cytosol::harness
