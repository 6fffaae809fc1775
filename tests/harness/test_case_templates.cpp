// The case templates: a check over a table's rows is one entry, a variant of a scene names only
// what it changes, and a case's reasons stay sentences with their measurements in a finding.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness/case_file.hpp"
#include "harness/checks.hpp"

using namespace cytosol::harness;
namespace fs = std::filesystem;

namespace {
const References& refs() {
  static const References r(std::string(CYTOSOL_SOURCE_DIR) + "/reference");
  return r;
}

json base_case(const std::string& name) {
  json d = json::parse(R"({
    "title": "t", "source": "s", "protocol": "mirrored_couette",
    "effects": ["fluid", "layer_force"],
    "parameters": {"channel_height_um": 9, "width_um": 4.0},
    "sweep": {"dt_us": [0.05, 0.1]},
    "tiers": {"quick": {"sweep": {"dt_us": [0.05]}}, "full": {}},
    "assumed": [{"key": "channel_height_um", "value": 9, "why": "w"}],
    "checks": [{"measure": "viscosity_mPas", "reference": "text.empty_channel.viscosity_mPas",
                "rel": 0.01, "why": "w"}]
  })");
  d["case"] = name;
  return d;
}

std::string message_of(const json& doc, const std::string& path) {
  try {
    parse_case(doc, path, refs());
  } catch (const CaseError& e) {
    return e.what();
  }
  return "accepted";
}

class TempCases : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("cytosol_templates_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const json& doc) {
    const fs::path p = dir / (name + ".json");
    std::ofstream(p) << doc.dump(1);
    return p.string();
  }
  fs::path dir;
};
}  // namespace

TEST(CaseTemplates, ForEachWritesOneCheckPerRowWithItsReferenceAndPoint) {
  json d = base_case("demo");
  d["checks"] = json::parse(R"([{"name": "{measure} at dt {dt_us}", "for_each": {"dt_us": "sweep",
      "measure": ["viscosity_mPas", "shear_rate_s"]}, "at": {"collision": "trt"},
      "reference": "text.empty_channel.{measure}", "rel": 0.01, "why": "w"}])");
  // text.empty_channel has a viscosity and no shear rate: the expansion is validated entry by
  // entry.
  const std::string msg = message_of(d, "cases/demo.json");
  EXPECT_NE(msg.find("checks[0] shear_rate_s at"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no entry 'text.empty_channel.shear_rate_s'"), std::string::npos) << msg;

  d["checks"][0]["for_each"].erase("measure");
  d["checks"][0]["measure"] = "viscosity_mPas";
  d["checks"][0]["name"] = "viscosity at dt {dt_us}";
  d["checks"][0]["reference"] = "text.empty_channel.viscosity_mPas";
  const Case c = parse_case(d, "cases/demo.json", refs());
  ASSERT_EQ(c.checks.size(), 2u);
  EXPECT_EQ(c.checks[0].name, "viscosity at dt 0.05");
  EXPECT_EQ(c.checks[1].name, "viscosity at dt 0.1");
  EXPECT_EQ(c.checks[1].at, json::parse(R"({"collision": "trt", "dt_us": 0.1})"));
}

TEST(CaseTemplates, ForEachRefusesAKeyAlsoInAtAndASweepTheCaseLacks) {
  json d = base_case("demo");
  d["checks"][0]["for_each"] = {{"dt_us", {0.05}}};
  d["checks"][0]["at"] = {{"dt_us", 0.05}};
  EXPECT_NE(message_of(d, "cases/demo.json").find("checks[0].for_each.dt_us: also given in at"),
            std::string::npos);
  d["checks"][0].erase("at");
  d["checks"][0]["for_each"] = {{"channel_height_um", "sweep"}};
  EXPECT_NE(message_of(d, "cases/demo.json").find("the case has no sweep over channel_height_um"),
            std::string::npos);
}

TEST_F(TempCases, AnExtendedCaseRunsTheBaseSceneWithOnlyWhatItNames) {
  write("base", base_case("base"));
  json variant = json::parse(R"({"case": "variant", "extend": "base", "title": "t2", "source": "s2",
      "parameters": {"collision": "bgk"}, "checks": []})");
  const Case v = parse_case(variant, write("variant", variant), refs());
  const Case b = load_case((dir / "base.json").string(), refs());
  const auto vp = resolve_points(v, "full", json::object());
  const auto bp = resolve_points(b, "full", json::object());
  ASSERT_EQ(vp.size(), bp.size());
  for (std::size_t i = 0; i < vp.size(); ++i) {
    json expected = bp[i];
    expected["collision"] = "bgk";
    EXPECT_EQ(vp[i], expected) << i;
  }
  EXPECT_EQ(v.assumed, b.assumed);
  EXPECT_TRUE(v.checks.empty());  // checks are never inherited
  EXPECT_EQ(v.title, "t2");

  variant["sweep"] = json::object();  // a key the variant gives replaces the base's whole
  EXPECT_EQ(
      resolve_points(parse_case(variant, write("variant", variant), refs()), "full", json::object())
          .size(),
      1u);
}

TEST_F(TempCases, ExtendRefusesAMissingBaseAndACycle) {
  json a = json::parse(
      R"({"case": "a", "extend": "nothing", "title": "t", "source": "s", "checks": []})");
  const std::string msg = message_of(a, write("a", a));
  EXPECT_NE(msg.find("a.json: extend: no case \"nothing\""), std::string::npos) << msg;
  a["extend"] = "b";
  json b = a;
  b["case"] = "b";
  b["extend"] = "a";
  write("b", b);
  EXPECT_NE(message_of(a, write("a", a)).find("a cycle?"), std::string::npos);
}

TEST(CaseTemplates, ReasonsAreASentenceAndAMissNamesItsFinding) {
  json d = base_case("demo");
  d["checks"][0]["why"] = std::string(201, 'w');
  EXPECT_NE(
      message_of(d, "cases/demo.json").find("checks[0].why: at most 200 characters (got 201)"),
      std::string::npos);
  d = base_case("demo");
  d["notes"] = std::string(301, 'n');
  EXPECT_NE(message_of(d, "cases/demo.json").find("notes: at most 300 characters"),
            std::string::npos);
  d = base_case("demo");
  d["checks"][0]["xfail"] = "a known miss";
  EXPECT_NE(
      message_of(d, "cases/demo.json").find("checks[0].finding: a known miss names the finding"),
      std::string::npos);
  d["checks"][0]["finding"] = "demo";
  EXPECT_NE(message_of(d, "cases/demo.json").find("expected \"<file>.md#<anchor>\""),
            std::string::npos);
  d["checks"][0]["finding"] = "demo.md#a-miss";
  EXPECT_EQ(parse_case(d, "cases/demo.json", refs()).checks[0].finding, "demo.md#a-miss");
}

// A value chosen to land on a paper number turns the check against that number, at the points
// that carry the value, into CALIBRATED: within tolerance, and counted as no reproduction.
TEST(CaseTemplates, ACheckAgainstTheNumberAParameterWasChosenFromIsCalibrated) {
  json d = base_case("demo");
  d["assumed"][0]["calibrated_from"] = {{"reference", "text.empty_channel.viscosity_mPas"},
                                        {"at", {{"dt_us", 0.05}}}};
  const Case c = parse_case(d, "cases/demo.json", refs());
  ASSERT_EQ(c.calibrations.size(), 1u);
  auto point = [](double dt, double eta) {
    return json{{"parameters", {{"dt_us", dt}}}, {"measured", {{"viscosity_mPas", eta}}}};
  };
  const auto r = evaluate_checks(
      c, refs(), json::array({point(0.05, 1.2), point(0.1, 1.2), point(0.05, 2.0)}));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].status, Status::calibrated);
  EXPECT_NE(r[0].detail.find("channel_height_um was chosen"), std::string::npos) << r[0].detail;
  EXPECT_EQ(r[1].status, Status::pass);  // dt 0.1 does not carry the chosen value
  EXPECT_EQ(r[2].status, Status::fail);  // missing the number it was chosen from is still a failure
  EXPECT_EQ(to_json(r[0])["status"], "CALIBRATED");
  EXPECT_EQ(overall({r[0], r[1]}), Status::pass);

  d["assumed"][0]["calibrated_from"] = {{"reference", "table9.nothing"}};
  EXPECT_NE(message_of(d, "cases/demo.json")
                .find("assumed[0].calibrated_from.reference: no entry \"table9.nothing\""),
            std::string::npos);
}
