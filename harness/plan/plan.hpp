#pragma once
// `cytosol plan`: a tier's points, each with its predicted wall time and memory on this machine
// (its work, harness/plan/point_work.hpp, at the measured rates, harness/plan/rates.hpp), the
// tier's total and peak, against the tier's budget. The cluster scripts read its --json form:
// one task per point, named by the `--only` arguments that select it.
#include <optional>
#include <string>
#include <vector>

#include "harness/case_file.hpp"
#include "harness/plan/rates.hpp"

namespace cytosol::harness {

struct PointPlan {
  json parameters;
  json only;  // the point's values of the keys that tell the tier's points apart
  double seconds_min = 0, seconds_max = 0, memory_bytes = 0;
};

struct CasePlan {
  std::string name, path;
  bool has_tier = false;
  std::vector<PointPlan> points;
};

struct TierPlan {
  std::string tier;
  std::optional<double> budget_s;  // the tier's wall-time budget on this machine, if it has one
  std::vector<CasePlan> cases;
  double seconds_min = 0, seconds_max = 0, peak_memory_bytes = 0;
  bool over_budget() const { return budget_s && seconds_max > *budget_s; }
};

// nightly: 8 h on this 2-core machine; quick and full have none.
std::optional<double> tier_budget_s(const std::string& tier);

// The tier's points of each case, resolved as `cytosol run --set` resolves them.
TierPlan plan_tier(const std::vector<std::string>& case_paths, const std::string& tier,
                   const json& overrides, const Rates& rates, const References& refs);
json to_json(const TierPlan& plan);
void print_plan(const TierPlan& plan, std::ostream& out);

}  // namespace cytosol::harness
