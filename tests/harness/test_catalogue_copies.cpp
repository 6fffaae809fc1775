// Cases are standalone JSON with no include, so a point that repeats another case's point is
// a copy that nothing else keeps in step. rbc_release_friction's DP point is rbc_release's
// phi 0.485, c* 1.7 r_h point with only the membrane's IB-DC friction fixed: its t_c is read
// against that point's, so the two must run the same cell, DPs and release.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "harness/case_file.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::harness;

const std::string kSource = CYTOSOL_SOURCE_DIR;

// The full-tier points of `name` that match `at`, resolved.
std::vector<json> full_points(const std::string& name, const json& at) {
  const References refs(kSource + "/reference");
  const Case c = load_case(kSource + "/cases/" + name + ".json", refs);
  std::vector<json> out;
  for (const json& p : resolve_points(c, "full", json::object()))
    if (point_matches(p, at)) out.push_back(p);
  return out;
}

void expect_only_the_friction_changed(const json& copy, const json& original) {
  const std::set<std::string> changed = {"coupling_rule", "coupling_pg_us"};
  for (const auto& [key, value] : original.items()) {
    if (changed.count(key)) continue;
    ASSERT_TRUE(copy.contains(key)) << key;
    EXPECT_EQ(copy[key], value) << "rbc_release_friction's DP point differs from rbc_release's in "
                                << key;
  }
  EXPECT_NE(copy["coupling_rule"], original["coupling_rule"]);
}

TEST(CatalogueCopies, TheFrictionCasesDpPointIsRbcReleasesWithOnlyTheFrictionChanged) {
  for (int seed = 1; seed <= 5; ++seed) {  // every seeding of the full tier
    const std::vector<json> copy =
        full_points("rbc_release_friction", {{"phi", 0.485}, {"seed", seed}});
    const std::vector<json> original =
        full_points("rbc_release", {{"phi", 0.485}, {"c_star_r_h", 1.7}, {"seed", seed}});
    ASSERT_EQ(copy.size(), 1u) << "seed " << seed;
    ASSERT_EQ(original.size(), 1u) << "seed " << seed;
    expect_only_the_friction_changed(copy[0], original[0]);
  }
}

}  // namespace
