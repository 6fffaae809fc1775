// Bad input is refused clearly: every parameter of every protocol documents its type, unit
// and range (docs/cases.md is printed from these specs), and a value outside the range is
// refused before anything runs with a message naming the file, the key and the range.
#include <filesystem>
#include <map>

#include "harness/case_file.hpp"
#include "harness/protocol.hpp"
#include "tests/stability/stability_support.hpp"

namespace cytosol::stability {
namespace {
namespace fs = std::filesystem;
using namespace cytosol::harness;

const std::string kSource = CYTOSOL_SOURCE_DIR;

// One case of the catalogue per protocol, to resolve points against.
std::map<std::string, Case> case_per_protocol(const References& refs) {
  std::map<std::string, Case> out;
  for (const auto& f : fs::directory_iterator(kSource + "/cases"))
    if (f.path().extension() == ".json") {
      Case c = load_case(f.path().string(), refs);
      out.emplace(c.protocol->name, std::move(c));
    }
  return out;
}

// A key named for its unit (box_um, dt_us, force_nN) says that unit in its spec.
bool named_for_a_unit(const std::string& key) {
  for (const char* suffix : {"_um", "_us", "_nN", "_mPas", "_Pa", "_um2", "_um3", "_s", "_pg"})
    if (key.ends_with(suffix)) return true;
  return false;
}

std::string refusal(const Case& c, const std::string& key, const json& value) {
  try {
    resolve_points(c, "quick", {{key, value}});
  } catch (const CaseError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CaseKeys, EveryParameterHasATypeAUnitAndARangeAndOutOfRangeIsRefusedWithIt) {
  const References refs(kSource + "/reference");
  const auto cases = case_per_protocol(refs);
  for (const auto& p : protocols()) {
    ASSERT_TRUE(cases.count(p.name)) << "no case in cases/ exercises protocol " << p.name;
    const Case& c = cases.at(p.name);
    for (const KeySpec& k : p.parameters) {
      const std::string where = p.name + "." + k.key;
      EXPECT_FALSE(k.doc.empty()) << where;
      EXPECT_FALSE(k.expected().empty()) << where;
      if (k.kind == Kind::choice) {
        const std::string m = refusal(c, k.key, "no-such-choice");
        EXPECT_NE(m.find("one of"), std::string::npos) << where << ": " << m;
      }
      if (k.kind != Kind::number && k.kind != Kind::integer) continue;
      if (named_for_a_unit(k.key)) {
        EXPECT_FALSE(k.unit.empty()) << where << " has no unit";
      }
      const bool lo = std::isfinite(k.min) && k.min > -1e299,
                 hi = std::isfinite(k.max) && k.max < 1e299;
      EXPECT_TRUE(lo && hi) << where << " has no finite range: " << k.expected();
      for (const double bad :
           {lo ? (k.min_exclusive ? k.min : k.min - 1) : NAN, hi ? k.max * 2 + 1 : NAN}) {
        if (std::isnan(bad)) continue;
        const std::string m = refusal(c, k.key, bad);
        EXPECT_NE(m.find(c.path), std::string::npos) << where << ": " << m;
        EXPECT_NE(m.find(k.key), std::string::npos) << where << ": " << m;
        EXPECT_NE(m.find(k.expected()), std::string::npos) << where << " = " << bad << ": " << m;
      }
      if (k.kind == Kind::integer) {
        EXPECT_NE(refusal(c, k.key, k.min + 0.5).find("an integer"), std::string::npos) << where;
      }
    }
  }
}

}  // namespace
}  // namespace cytosol::stability
