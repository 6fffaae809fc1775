#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "harness/checks.hpp"
#include "harness/protocol.hpp"
#include "harness/reference.hpp"
#include "scratch_dir.hpp"

using namespace cytosol::harness;

TEST(Tolerance, IsAbsPlusRelTimesReference) {
  EXPECT_TRUE(within_tolerance(1.0099, 1.0, 0.01, 0.0));
  EXPECT_FALSE(within_tolerance(1.0101, 1.0, 0.01, 0.0));
  EXPECT_TRUE(within_tolerance(1.0101, 1.0, 0.01, 0.0002));
  EXPECT_TRUE(within_tolerance(-0.9901, -1.0, 0.01, 0.0));  // |r| for negative references
  EXPECT_FALSE(within_tolerance(0.0, 0.0 + 1e-9, 0.0, 0.0));
  EXPECT_TRUE(within_tolerance(0.0, 0.0, 0.0, 0.0));
}

TEST(Tolerance, NonFiniteNeverPasses) {
  EXPECT_FALSE(within_tolerance(NAN, 1.0, 1e9, 1e9));
  EXPECT_FALSE(within_tolerance(INFINITY, 1.0, 1e9, 1e9));
  EXPECT_FALSE(within_bounds(NAN, -1e9, 1e9));
}

TEST(Tolerance, BoundsAreInclusive) {
  EXPECT_TRUE(within_bounds(14.2, 14.2, 14.25));
  EXPECT_TRUE(within_bounds(14.25, 14.2, 14.25));
  EXPECT_FALSE(within_bounds(14.26, 14.2, 14.25));
}

TEST(Statuses, XfailAndXpassAndSkip) {
  std::vector<CheckResult> r(3);
  r[0].status = Status::pass;
  r[1].status = Status::xfail;
  r[2].status = Status::skip;
  EXPECT_EQ(overall(r), Status::pass);
  r[1].status = Status::xpass;  // an XPASS counts as a failure until the case is updated
  EXPECT_EQ(overall(r), Status::fail);
  r[2].status = Status::error;
  EXPECT_EQ(overall(r), Status::error);
}

TEST(Points, MatchOnEveryKeyOfAt) {
  const json p = {{"dt_us", 0.05}, {"collision", "trt"}};
  EXPECT_TRUE(point_matches(p, json::object()));
  EXPECT_TRUE(point_matches(p, {{"dt_us", 0.05}}));
  EXPECT_TRUE(point_matches(p, {{"dt_us", 0.05000000000000001}}));
  EXPECT_FALSE(point_matches(p, {{"dt_us", 0.1}}));
  EXPECT_FALSE(point_matches(p, {{"collision", "bgk"}}));
  EXPECT_FALSE(point_matches(p, {{"grid_um", 1.0}}));
}

namespace {
const References& refs() {
  static const References r(std::string(CYTOSOL_SOURCE_DIR) + "/reference");
  return r;
}
json ordering_case() {
  return json::parse(R"({
    "case": "demo", "title": "t", "source": "s", "protocol": "mirrored_couette",
    "effects": ["fluid", "layer_force"], "tiers": {"quick": {}},
    "checks": [{"measure": "viscosity_mPas", "along": "dt_us", "order": "increasing", "why": "w"}]
  })");
}
json point(double dt, double eta) {
  return {{"parameters", {{"dt_us", dt}}}, {"measured", {{"viscosity_mPas", eta}}}};
}
}  // namespace

TEST(Ordering, PassesOnlyWhenStrictlyMonotoneAlongTheParameter) {
  const Case c = parse_case(ordering_case(), "cases/demo.json", refs());
  EXPECT_EQ(evaluate_checks(c, refs(), json::array({point(0.1, 2.0), point(0.05, 1.0)}))[0].status,
            Status::pass);  // sorted by dt, not by file order
  EXPECT_EQ(evaluate_checks(c, refs(), json::array({point(0.05, 1.0), point(0.1, 1.0)}))[0].status,
            Status::fail);
  EXPECT_EQ(evaluate_checks(c, refs(), json::array({point(0.05, 1.0)}))[0].status, Status::skip);
}

TEST(Ordering, RefusesATolerance) {
  json d = ordering_case();
  d["checks"][0]["rel"] = 0.1;
  EXPECT_THROW(parse_case(d, "cases/demo.json", refs()), CaseError);
  d = ordering_case();
  d["checks"][0]["order"] = "sideways";
  EXPECT_THROW(parse_case(d, "cases/demo.json", refs()), CaseError);
}

TEST(Ordering, ConstantHoldsEveryPointWithinItsToleranceOfTheFirst) {
  json d = ordering_case();
  d["checks"][0]["order"] = "constant";
  d["checks"][0]["rel"] = 0.01;
  const Case c = parse_case(d, "cases/demo.json", refs());
  // The first point is the one with the smallest dt, whatever the file order.
  EXPECT_EQ(evaluate_checks(c, refs(),
                            json::array({point(0.2, 2.015), point(0.05, 2.0), point(0.1, 1.99)}))[0]
                .status,
            Status::pass);
  EXPECT_EQ(evaluate_checks(c, refs(), json::array({point(0.2, 2.03), point(0.05, 2.0)}))[0].status,
            Status::fail);
  d["checks"][0].erase("rel");
  EXPECT_THROW(parse_case(d, "cases/demo.json", refs()), CaseError);  // constant needs a tolerance
}

namespace {

class SigmaReferences : public ScratchDir {};

// A reference that is itself a measurement (another code's, with its stderr) widens an n_sigma
// check by its own error in quadrature; one without stays the measured error alone.
TEST_F(SigmaReferences, CombineTheReferencesOwnStandardError) {
  {
    std::ofstream f(dir / "refs.json");
    f << R"({"entries": {"peer.eta": {"value": 1.0, "stderr": 0.1}, "paper.eta": {"value": 1.0}}})";
  }
  const References refs(dir.string());
  Case c;
  c.protocol = find_protocol("parallel_plates");
  for (const char* name : {"peer.eta", "paper.eta"}) {
    Check k;
    k.measure = "viscosity_mPas";
    k.reference = name;
    k.n_sigma = 2.0;
    c.checks.push_back(k);
  }
  const json points =
      json::array({{{"parameters", json::object()},
                    {"measured", {{"viscosity_mPas", 1.25}, {"viscosity_mPas_stderr", 0.1}}}}});
  const auto r = evaluate_checks(c, refs, points);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].status, Status::pass);  // |0.25| <= 2 hypot(0.1, 0.1) = 0.283
  EXPECT_EQ(r[1].status, Status::fail);  // |0.25| > 2 * 0.1
}

}  // namespace

namespace {
// A parallel-plate check over seedings: Table A5's 2.8 mPa s at phi 0.5, r_h 0.5, gamma 1.5.
json seeded_case(const json& extra) {
  json d = json::parse(R"({
    "case": "demo", "title": "t", "source": "s", "protocol": "parallel_plates",
    "effects": ["fluid", "particles", "coupling", "point_loads"], "tiers": {"quick": {}},
    "checks": [{"measure": "viscosity_mPas", "over": "seed", "rel": 0.01, "null": 1.2,
                "reference": "tableA5.phi0.5.r0.5.g1.5.viscosity_mPas", "why": "w"}]
  })");
  d["checks"][0].update(extra);
  return d;
}
json seedings(std::initializer_list<double> eta) {
  json pts = json::array();
  int seed = 1;
  for (double e : eta)
    pts.push_back(
        {{"parameters", {{"seed", seed++}, {"phi", 0.5}}}, {"measured", {{"viscosity_mPas", e}}}});
  return pts;
}
std::vector<CheckResult> judged(const json& extra, const json& points) {
  return evaluate_checks(parse_case(seeded_case(extra), "cases/demo.json", refs()), refs(), points);
}
}  // namespace

TEST(Seedings, ACheckOverSeedsJudgesTheirMeanOnce) {
  const auto r = judged(json::object(), seedings({2.7, 2.9, 2.8, 3.0}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(*r[0].measured, 2.85, 1e-12);
  EXPECT_EQ(r[0].status, Status::fail);  // 1% of 2.8 leaves out 2.85
  EXPECT_NE(r[0].detail.find("mean of 4 points over seed"), std::string::npos) << r[0].detail;
  EXPECT_FALSE(r[0].at.contains("seed"));
}

TEST(Seedings, TheScatterAddsToTheStatedTolerance) {
  // standard error of the four: 0.0645, so 1% of 2.8 and 2 of them hold 2.85
  EXPECT_EQ(judged({{"n_sigma", 2}}, seedings({2.7, 2.9, 2.8, 3.0}))[0].status, Status::pass);
  // one seeding has no scatter: the stated tolerance alone
  EXPECT_EQ(judged({{"n_sigma", 2}}, seedings({2.85}))[0].status, Status::fail);
  EXPECT_EQ(judged({{"n_sigma", 2}}, seedings({2.81}))[0].status, Status::pass);
}

TEST(Seedings, AScatterThatHoldsTheNullIsAnError) {
  const auto r = judged({{"n_sigma", 2}}, seedings({1.0, 5.0}));  // 3 +- 2: 1.2 inside 2 se
  EXPECT_EQ(r[0].status, Status::error);
  EXPECT_NE(r[0].detail.find("holds the null"), std::string::npos) << r[0].detail;
}
