// Every "finding" of the catalogue names an entry that exists: the numbers that left a case
// file are where its link says.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/case_file.hpp"

using namespace cytosol::harness;
namespace fs = std::filesystem;

namespace {
const fs::path kSource = CYTOSOL_SOURCE_DIR;

// Empty when `link` ("<file>.md#<anchor>") names a heading of docs/findings/, else why not.
std::string missing(const std::string& link) {
  const auto hash = link.find('#');
  const fs::path file = kSource / "docs" / "findings" / link.substr(0, hash);
  std::ifstream in(file);
  if (!in) return "no file " + file.string();
  std::stringstream text;
  text << in.rdbuf();
  const std::string anchor = "{#" + link.substr(hash + 1) + "}";
  return text.str().find(anchor) == std::string::npos ? file.string() + " has no " + anchor : "";
}
}  // namespace

TEST(CatalogueFindings, EveryLinkOfEveryCaseNamesAnEntry) {
  const References refs((kSource / "reference").string());
  std::size_t links = 0;
  for (const auto& f : fs::directory_iterator(kSource / "cases")) {
    if (f.path().extension() != ".json") continue;
    const Case c = load_case(f.path().string(), refs);
    for (const Check& k : c.checks) {
      if (!k.xfail.empty()) {
        EXPECT_FALSE(k.finding.empty()) << c.name << ": " << k.name;
      }
      if (k.finding.empty()) continue;
      ++links;
      EXPECT_EQ(missing(k.finding), "") << c.name << ": check " << k.name;
    }
    for (const json& a : c.assumed) {
      if (!a.contains("finding")) continue;
      ++links;
      EXPECT_EQ(missing(a["finding"]), "") << c.name << ": assumed " << a["key"];
    }
  }
  EXPECT_GT(links,
            100u);  // the catalogue links its findings; none at all means the parser lost them
}
