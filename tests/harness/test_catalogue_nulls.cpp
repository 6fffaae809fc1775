// Every check of the catalogue can fail without its physics: it states the value its measure
// takes with the physics under test absent (its null) and its window leaves that value out,
// or it says why no such value exists. A strict ordering needs neither (no dependence fails it).
#include <gtest/gtest.h>

#include <filesystem>

#include "harness/case_file.hpp"

using namespace cytosol::harness;
namespace fs = std::filesystem;

namespace {
const fs::path kSource = CYTOSOL_SOURCE_DIR;

bool strictly_ordered(const Check& k) { return k.order == "increasing" || k.order == "decreasing"; }
}  // namespace

TEST(CatalogueNulls, NoWindowOfAnyCheckHoldsItsNull) {
  const References refs((kSource / "reference").string());
  std::size_t with_null = 0, checks = 0;
  for (const auto& f : fs::directory_iterator(kSource / "cases")) {
    if (f.path().extension() != ".json") continue;
    const Case c = load_case(f.path().string(), refs);
    for (const Check& k : c.checks) {
      ++checks;
      if (strictly_ordered(k)) continue;
      const std::string where = c.name + ": check " + k.name;
      ASSERT_TRUE(k.null || !k.no_null.empty()) << where << " states no null and no no_null";
      if (!k.null) continue;
      ++with_null;
      const auto window = static_window(k, refs);
      ASSERT_TRUE(window) << where << ": a null needs a window fixed by the case";
      EXPECT_FALSE(*k.null >= window->first && *k.null <= window->second)
          << where << ": [" << window->first << ", " << window->second << "] holds the null "
          << *k.null;
    }
  }
  EXPECT_GT(checks, 200u);  // every case's checks, templates expanded
  EXPECT_GT(with_null, checks / 2);
}
