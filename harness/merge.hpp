#pragma once
// `cytosol merge DIR --out PATH`: the point results of a case's tier, written by separate
// `cytosol run --only ... --label ...` runs (one per cluster task), combined into the one result
// file a direct run of the tier writes: the tier's points in its order, checked and judged by
// the runner's own code (harness/result.hpp). A point that failed or never ran is listed under
// "missing" with the reason, and makes the result ERROR.
#include <string>

namespace cytosol::harness {

// Merges every (case, tier) whose parts are in `dir`: into `out` when it names a .json file
// (then `dir` must hold parts of one case and tier), else into out/<case>.<tier>.json.
// Exit status as `cytosol run`'s: 0 pass, 1 a check failed, 2 bad input, 3 error or missing.
int merge_results(const std::string& dir, const std::string& out, const std::string& cases_dir,
                  const std::string& reference_dir);

}  // namespace cytosol::harness
