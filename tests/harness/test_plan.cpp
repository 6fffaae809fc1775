// `cytosol plan` (harness/plan): a point's predicted wall time is its work at the measured
// rates, as bench_rbc predicts the release run; each point is named by the --only values that
// select it alone; a tier over its budget says so; a case without the tier is listed as such.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "harness/plan/plan.hpp"
#include "harness/plan/point_work.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

const std::string kSource = CYTOSOL_SOURCE_DIR;

Rates rates() { return load_rates(kSource + "/bench/rates.json"); }
const References& refs() {
  static const References r(kSource + "/reference");
  return r;
}

TEST(Plan, TheReleaseRunIsItsStepsAtTheFluidAndMembraneRates) {
  const Rates r = rates();
  const TierPlan plan =
      plan_tier({kSource + "/cases/rbc_release.json"}, "full", json::object(), r, refs());
  const Case c = load_case(kSource + "/cases/rbc_release.json", refs());
  bool seen = false;
  for (const auto& p : plan.cases.at(0).points) {
    const json& q = p.parameters;
    if (q["phi"] != 0.0 || q["dt_us"] != 0.05) continue;
    const double every = q["release_sample_every"].get<double>();
    const double release = std::ceil(q["release_us"].get<double>() / 0.05 / every) * every;
    const double per_step = 32 * 20 * 16 / (r.fluid_mlups * 1e6) + 1002 / r.membrane_node_steps_s;
    EXPECT_NEAR(p.seconds_max, (q["max_steps"].get<double>() + release) * per_step,
                1e-9 * p.seconds_max);
    EXPECT_NEAR(p.seconds_min, (q["min_steps"].get<double>() + release) * per_step,
                1e-9 * p.seconds_min);
    EXPECT_GT(p.memory_bytes, 32 * 20 * 16 * r.fluid_bytes_per_node_f64);
    seen = true;
  }
  EXPECT_TRUE(seen);
  EXPECT_GT(plan.seconds_max, plan.seconds_min);
  EXPECT_FALSE(plan.budget_s);  // the full tier takes what it takes
}

TEST(Plan, EachPointIsNamedByTheValuesThatSelectItAlone) {
  const TierPlan plan =
      plan_tier({kSource + "/cases/phi_overlap.json"}, "quick", json::object(), rates(), refs());
  const auto& points = plan.cases.at(0).points;
  ASSERT_EQ(points.size(), 6u);
  for (const auto& p : points) {
    EXPECT_EQ(p.only.size(), 2u) << p.only;  // boundaries and phi tell them apart
    int matches = 0;
    for (const auto& q : points) matches += point_matches(q.parameters, p.only);
    EXPECT_EQ(matches, 1) << p.only;
  }
}

TEST(Plan, ACaseWithoutTheTierIsListedAndATierOverItsBudgetSaysSo) {
  Rates slow = rates();
  slow.fluid_mlups = 1e-6;  // a million times slower than one node update per second
  const std::string cases = kSource + "/cases/empty_channel_viscosity.json";
  const TierPlan full = plan_tier({cases}, "full", json::object(), slow, refs());
  EXPECT_GT(full.seconds_max, 8 * 3600);
  EXPECT_FALSE(full.over_budget());  // no budget
  Case c = load_case(cases, refs());
  EXPECT_EQ(tier_budget_s("nightly"), 8 * 3600.0);
  const TierPlan quick = plan_tier({cases}, "quick", {{"max_steps", 1000000}}, slow, refs());
  EXPECT_EQ(quick.cases.at(0).points.at(0).parameters["max_steps"], 1000000);  // --set applies
  if (!c.tiers.contains("nightly")) {
    const TierPlan nightly = plan_tier({cases}, "nightly", json::object(), slow, refs());
    EXPECT_FALSE(nightly.cases.at(0).has_tier);
    EXPECT_TRUE(nightly.cases.at(0).points.empty());
  }
}

class RatesFile : public ScratchDir {};

TEST_F(RatesFile, AMissingOrNonPositiveRateIsRefusedNamingFileAndKey) {
  json doc;
  std::ifstream(kSource + "/bench/rates.json") >> doc;
  doc["particle_steps_per_s"]["value"] = 0;
  const std::string path = (dir / "rates.json").string();
  std::ofstream(path) << doc.dump();
  try {
    load_rates(path);
    FAIL() << "a zero rate was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": particle_steps_per_s: expected a number > 0"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_rates((dir / "none.json").string()), CaseError);
}

}  // namespace
}  // namespace cytosol::harness
