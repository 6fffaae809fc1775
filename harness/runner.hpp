#pragma once
// `cytosol run`: a case and a tier in, a checked result file out.
#include <string>

#include "harness/checkpoint.hpp"
#include "harness/schema.hpp"
#include "harness/snapshot/snapshot_series.hpp"

namespace cytosol::harness {

struct RunOptions {
  std::string tier = "quick";
  std::string out_dir = "results";
  json overrides = json::object();  // --set key=value
  // --only key=value: runs just the tier's points that match all of them (as a check's `at`
  // matches); needs a label, so that the partial result does not replace the tier's.
  json only = json::object();
  std::string label;  // names a variant: results/<case>.<tier>.<label>.json
  // A case whose protocol lacks a key of `overrides` is not run (status 0) instead of refused:
  // a model change applied to the whole catalogue runs only where the changed effect exists.
  bool skip_if_unknown = false;
  bool progress = true;
  // Continue from the checkpoints beside the result (harness/checkpoint.hpp).
  bool resume = false;
  // In-point checkpoints, for the protocols that save them; every 10 minutes by default.
  CheckpointInterval checkpoint_every{.wall_s = 600, .steps = 0};
  // --snapshot-every-us, --snapshot-fluid: in place of the tier's "snapshots", when on.
  SnapshotRequest snapshots;
};

// Exit status: 0 all checks pass, 1 a check failed, 2 bad input, 3 unstable, 4 (kExitTerminated)
// stopped by SIGTERM with its checkpoints saved, to be continued with --resume.
constexpr int kExitTerminated = 4;
int run_case(const std::string& case_path, const std::string& reference_dir, const RunOptions& o);
// `cytosol compare`: re-diffs stored results against the current cases and references.
int compare_results(const std::string& results_dir, const std::string& cases_dir,
                    const std::string& reference_dir);

std::string commit_id();

}  // namespace cytosol::harness
