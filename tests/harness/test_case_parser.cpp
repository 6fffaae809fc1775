// One test per kind of bad input: each must be refused with a message naming
// the file and the key.
#include <gtest/gtest.h>

#include <fstream>

#include "harness/case_file.hpp"

using namespace cytosol::harness;

namespace {
const References& refs() {
  static const References r(std::string(CYTOSOL_SOURCE_DIR) + "/reference");
  return r;
}

json valid() {
  return json::parse(R"({
    "case": "demo", "title": "t", "source": "s", "protocol": "mirrored_couette",
    "effects": ["fluid", "layer_force"],
    "parameters": {"channel_height_um": 9},
    "sweep": {"dt_us": [0.05, 0.1]},
    "tiers": {"quick": {"sweep": {"dt_us": [0.05]}}, "full": {}},
    "assumed": [{"key": "k", "value": 1, "why": "w"}],
    "checks": [{"measure": "viscosity_mPas", "reference": "text.empty_channel.viscosity_mPas",
                "rel": 0.01, "why": "w"}]
  })");
}

// Expects a CaseError whose message contains every fragment.
void expect_refused(const json& doc, std::initializer_list<const char*> fragments) {
  try {
    parse_case(doc, "cases/demo.json", refs());
    FAIL() << "accepted: " << doc.dump();
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cases/demo.json"), std::string::npos) << msg;
    for (const char* f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << msg << " lacks " << f;
  }
}
}  // namespace

TEST(CaseParser, AcceptsTheValidCase) {
  const Case c = parse_case(valid(), "cases/demo.json", refs());
  EXPECT_EQ(c.checks.size(), 1u);
  EXPECT_EQ(resolve_points(c, "quick", json::object()).size(), 1u);
  EXPECT_EQ(resolve_points(c, "full", json::object()).size(), 2u);
  EXPECT_EQ(resolve_points(c, "full", json::object())[1]["dt_us"], 0.1);
  EXPECT_EQ(resolve_points(c, "quick", json::object())[0]["viscosity_mPas"], 1.2);  // default
}

TEST(CaseParser, RefusesUnknownTopLevelKey) {
  json d = valid();
  d["colour"] = "red";
  expect_refused(d, {"colour", "unknown key"});
}

TEST(CaseParser, RefusesMissingRequiredKey) {
  json d = valid();
  d.erase("checks");
  expect_refused(d, {"checks", "missing"});
}

TEST(CaseParser, RefusesWrongType) {
  json d = valid();
  d["parameters"]["channel_height_um"] = "tall";
  expect_refused(d, {"parameters.channel_height_um", "expected a number"});
}

TEST(CaseParser, RefusesUnknownParameter) {
  json d = valid();
  d["parameters"]["viscosity_Pas"] = 1.2;
  expect_refused(d, {"parameters.viscosity_Pas", "unknown parameter"});
}

TEST(CaseParser, RefusesTheRetiredFemtogramKeyNamingItsSuccessor) {
  json d = valid();
  d["parameters"]["density_fg_um3"] = 1.0;
  expect_refused(
      d, {"parameters.density_fg_um3", "unknown parameter", "picogram", "now density_pg_um3"});
  json s = valid();
  s["sweep"]["density_fg_um3"] = {1.0};
  expect_refused(s, {"sweep.density_fg_um3", "now density_pg_um3"});
}

TEST(CaseParser, RefusesOutOfRangeWithTheRange) {
  json d = valid();
  d["parameters"]["viscosity_mPas"] = -1.2;
  expect_refused(d, {"parameters.viscosity_mPas", "(0,", "got -1.2"});
}

TEST(CaseParser, RefusesBadChoice) {
  json d = valid();
  d["parameters"]["collision"] = "mrt";
  expect_refused(d, {"parameters.collision", "one of bgk, trt"});
}

TEST(CaseParser, RefusesMissingReference) {
  json d = valid();
  d["checks"][0]["reference"] = "table99.nothing";
  expect_refused(d, {"checks[0].reference", "table99.nothing"});
}

TEST(CaseParser, RefusesCheckWithoutWhy) {
  json d = valid();
  d["checks"][0].erase("why");
  expect_refused(d, {"checks[0].why"});
}

TEST(CaseParser, RefusesCheckWithoutTolerance) {
  json d = valid();
  d["checks"][0].erase("rel");
  expect_refused(d, {"checks[0]", "rel, abs or n_sigma"});
}

TEST(CaseParser, RefusesUnknownMeasure) {
  json d = valid();
  d["checks"][0]["measure"] = "colour";
  expect_refused(d, {"checks[0].measure", "colour"});
}

TEST(CaseParser, RefusesNameNotMatchingFile) {
  json d = valid();
  d["case"] = "other";
  expect_refused(d, {"case", "\"demo\""});
}

TEST(CaseParser, RefusesUnknownProtocol) {
  json d = valid();
  d["protocol"] = "rheometer";
  expect_refused(d, {"protocol", "mirrored_couette"});
}

TEST(CaseParser, RefusesEffectTheProtocolCannotBuild) {
  json d = valid();
  d["effects"].push_back("membrane");
  expect_refused(d, {"effects", "membrane"});
}

TEST(CaseParser, RefusesMissingRequiredEffect) {
  json d = valid();
  d["effects"] = json::array({"fluid"});
  expect_refused(d, {"effects", "layer_force"});
}

TEST(CaseParser, RefusesAnUnknownEffectNamingTheRegisteredOnes) {
  json d = valid();
  d["effects"].push_back("gravity");
  expect_refused(d, {"effects", "gravity", "point_loads"});
}

TEST(CaseParser, RefusesARetiredEffectNameNamingItsSuccessor) {
  json d = valid();
  d["effects"] = json::array({"fluid", "external"});
  expect_refused(d, {"effects", "layer_force", "point_loads"});
  d["effects"] = json::array({"fluid", "walls", "layer_force"});
  expect_refused(d, {"effects", "walls", "fluid"});
}

TEST(CaseParser, RefusesSweepThatIsNotAList) {
  json d = valid();
  d["sweep"]["dt_us"] = 0.05;
  expect_refused(d, {"sweep.dt_us", "list"});
}

TEST(CaseParser, RefusesBadValueInsideASweep) {
  json d = valid();
  d["tiers"]["full"]["sweep"] = {{"dt_us", {0.05, -1}}};
  expect_refused(d, {"tiers.full.sweep.dt_us[1]"});
}

TEST(CaseParser, RefusesUnknownTier) {
  json d = valid();
  d["tiers"]["weekly"] = json::object();
  expect_refused(d, {"tiers.weekly", "quick, nightly or full"});
}

TEST(CaseParser, RefusesAssumptionWithoutReason) {
  json d = valid();
  d["assumed"][0].erase("why");
  expect_refused(d, {"assumed[0].why"});
}

TEST(CaseParser, RefusesBadBounds) {
  json d = valid();
  d["checks"][0]["bounds"] = {3, 1};
  expect_refused(d, {"checks[0].bounds", "lo <= hi"});
}

TEST(CaseParser, RefusesUnknownOverride) {
  const Case c = parse_case(valid(), "cases/demo.json", refs());
  EXPECT_THROW(resolve_points(c, "quick", {{"nonsense", 1}}), CaseError);
  EXPECT_THROW(resolve_points(c, "quick", {{"dt_us", -1.0}}), CaseError);
}

TEST(CaseParser, RefusesInvalidJsonFile) {
  const std::string path = testing::TempDir() + "/broken.json";
  std::ofstream(path) << "{ \"case\": ";
  try {
    load_case(path, refs());
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(CaseParser, EveryCatalogueCaseIsValid) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& f : fs::directory_iterator(std::string(CYTOSOL_SOURCE_DIR) + "/cases")) {
    if (f.path().extension() != ".json") continue;
    EXPECT_NO_THROW(load_case(f.path().string(), refs())) << f.path();
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(CaseParser, RefusesANumberTooLargeForADoubleAsInvalidJson) {
  // Found by ci/fuzz: the JSON reader's overflow is an out_of_range, not a parse_error.
  const std::string path = ::testing::TempDir() + "/overflow.json";
  std::ofstream(path) << R"({"case": "overflow", "title": 2E2222})";
  try {
    load_case(path, refs());
    FAIL() << "accepted a number past the double range";
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
  }
}

TEST(CaseParser, RefusesSnapshotsAProtocolDoesNotWrite) {
  json doc = valid();  // mirrored_couette watches no scene
  doc["tiers"]["quick"]["snapshots"] = {{"every_us", 100}};
  expect_refused(doc, {"tiers.quick.snapshots", "protocol mirrored_couette writes no snapshots"});
}

TEST(CaseParser, RefusesABadSnapshotRequestNamingTheKey) {
  json doc = valid();
  doc["tiers"]["quick"]["snapshots"] = {{"every_us", -1}};
  expect_refused(doc, {"tiers.quick.snapshots.every_us", "expected a number >= 0"});
  doc["tiers"]["quick"]["snapshots"] = {{"fluid", "slab_w"}};
  expect_refused(doc,
                 {"tiers.quick.snapshots.fluid", "expected box, none, slab_x, slab_y or slab_z"});
  doc["tiers"]["quick"]["snapshots"] = {{"every", 1}};
  expect_refused(doc, {"tiers.quick.snapshots.every", "unknown key (expected every_us, fluid)"});
}

TEST(CaseParser, RefusesAWindowThatHoldsItsNull) {
  json d = valid();
  d["checks"][0]["null"] = 1.205;  // inside 1.2 +- 1%
  expect_refused(d, {"checks[0].null", "holds the null 1.205"});
  d["checks"][0]["null"] = 1.0;  // the same check, its null outside
  EXPECT_EQ(parse_case(d, "cases/demo.json", refs()).checks[0].null, 1.0);
}

TEST(CaseParser, RefusesANullAndAReasonForNone) {
  json d = valid();
  d["checks"][0]["null"] = 1.0;
  d["checks"][0]["no_null"] = "a health check";
  expect_refused(d, {"checks[0].no_null", "not both"});
}

TEST(CaseParser, TurnsAToleranceOnTheEffectIntoItsWindow) {
  json d = valid();
  d["checks"][0].erase("rel");
  d["checks"][0]["null"] = 1.0;
  d["checks"][0]["rel_effect"] = 0.1;  // 10% of the effect 1.2 - 1.0
  const Check k = parse_case(d, "cases/demo.json", refs()).checks[0];
  ASSERT_TRUE(k.abs);
  EXPECT_NEAR(*k.abs, 0.02, 1e-15);
  d["checks"][0]["rel"] = 0.01;
  expect_refused(d, {"checks[0].rel_effect", "replaces rel and abs"});
  d["checks"][0].erase("rel");
  d["checks"][0].erase("null");
  expect_refused(d, {"checks[0].rel_effect", "needs the check's null"});
}
