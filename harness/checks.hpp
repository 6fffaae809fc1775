#pragma once
// The one comparison rule (docs/cases.md, the check keys), written once.
#include <optional>
#include <string>
#include <vector>

#include "harness/case_file.hpp"

namespace cytosol::harness {

enum class Status { pass, fail, error, skip, xfail, xpass, calibrated };
std::string to_string(Status s);

// |m - r| <= abs + rel |r|
bool within_tolerance(double measured, double reference, double rel, double abs);
bool within_bounds(double measured, double lo, double hi);

struct CheckResult {
  std::string name, measure, reference_name, unit, why, xfail, finding, proxy, variant;
  json at;
  std::optional<double> measured, measured_stderr, reference, rel, abs, n_sigma, null, rel_effect;
  std::string no_null;
  std::optional<std::pair<double, double>> bounds;
  Status status = Status::skip;
  std::string detail;
};

// Evaluates every check against the measured points (each {"parameters", "measured"}).
// A check whose point did not run in this tier is SKIP.
std::vector<CheckResult> evaluate_checks(const Case& c, const References& refs, const json& points);
// Overall status of a run: error > fail/xpass > pass (skip, xfail and calibrated do not fail a
// run).
Status overall(const std::vector<CheckResult>& checks);
json to_json(const CheckResult& r);

}  // namespace cytosol::harness
