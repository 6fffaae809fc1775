#pragma once
// A result file's derived half: from the finished points of a case's tier, the effects that ran,
// the totals of their costs, the checks and the status. One function, so that `cytosol run`,
// `cytosol merge` and `cytosol compare` judge the same points the same way.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "harness/case_file.hpp"
#include "harness/checks.hpp"

namespace cytosol::harness {

// The result's first half: the case, its tier, the build, now, the case's assumptions, the
// run's --set overrides and the units of the protocol's parameters and measures.
json result_head(const Case& c, const std::string& tier, const std::string& commit,
                 const json& overrides);

// Fills result's effects, points, checks, cost, summary, status (and error when `error` is
// non-empty) from `points`, each {"parameters", "measured", "series", "effects", "cost", ...}.
// With an error the run is incomplete: a check whose point is not among `points` is ERROR with
// the detail "not measured: <unmeasured>" instead of SKIP, and the status is ERROR.
std::vector<CheckResult> complete_result(json& result, const Case& c, const References& refs,
                                         const json& points, const std::string& error,
                                         const std::string& unmeasured);

// The per-point and per-run cost entry: wall time, steps, seconds by effect, MLUPS.
json cost_json(double wall_s, std::int64_t steps, double node_updates,
               const std::map<std::string, double>& by_effect);

// Prints each check's line and the count, as `cytosol run` ends.
void print_checks(const std::string& name, const std::vector<CheckResult>& checks);
// Exit status of a run from its status: 0 pass, 1 fail, 3 error.
int exit_code(Status s);

}  // namespace cytosol::harness
