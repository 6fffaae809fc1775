#pragma once
// Nothing lost (`cytosol run ... --resume`), at two levels:
//  - the run: the points of a sweep already finished, kept by the runner beside the result
//    (<result>.checkpoint.json) and skipped on resume;
//  - the point: the scene's state (Scene::save_state) plus a small JSON blob of the
//    protocol's loop state, saved from the protocol's loop boundaries at an interval
//    (<result>.point<i>.ckpt) and loaded on resume.
// Both carry a header (magic, format, kind, case, parameter hash, commit): a corrupt or
// foreign checkpoint is refused with a CheckpointError naming the file and what differs.
// Both are written whole or not at all (harness/io/atomic_file.hpp).
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "harness/schema.hpp"

namespace cytosol {
class Scene;
}

namespace cytosol::harness {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// 64-bit FNV-1a of the bytes, as 16 hex digits: the parameter hash and the payload check.
std::string fnv1a_hex(std::string_view bytes);

// What a checkpoint must match to be resumed: written into its header, checked on reading.
struct CheckpointIdentity {
  std::string case_name;
  std::string parameters_hash;  // fnv1a_hex of the resolved parameters it covers
  std::string commit;
};

// Checks magic, format, kind and identity of a header; throws CheckpointError naming `file`.
void check_checkpoint_header(const json& header, std::string_view kind,
                             const CheckpointIdentity& id, const std::string& file);
json checkpoint_header(std::string_view kind, const CheckpointIdentity& id);

// When a point saves: every `wall_s` seconds and/or every `steps` steps (0: off).
struct CheckpointInterval {
  double wall_s = 0;
  std::int64_t steps = 0;
};

// The in-point checkpoint a protocol reaches through Progress::checkpoint(). A
// default-constructed one is off: resume() finds nothing and boundary() saves nothing.
//
//   json loop = cp.resume(scene, "steady");    // after the scene is built, before its loop
//   if (!loop.is_null()) { i = loop["i"]; series = loop["series"]; }
//   for (; i < n; ++i) { scene.run(k); ...; cp.boundary(scene, "steady", {{"i", i + 1}, ...}); }
//
// The stage names the loop, so a protocol with several loops resumes the right one
// (pending_stage()). Loop state must hold everything the loop carries between
// iterations; doubles survive JSON bit for bit.
class PointCheckpoint {
 public:
  PointCheckpoint() = default;
  // With `resume`, reads and checks `path` if it exists (throws CheckpointError).
  PointCheckpoint(std::string path, CheckpointIdentity id, CheckpointInterval every, bool resume);

  // The stage of the checkpoint waiting to be resumed, "" when none.
  const std::string& pending_stage() const { return pending_stage_; }
  // When a checkpoint of `stage` waits: loads the scene from it (CheckpointError when the
  // scene does not match) and returns the loop state, once; else null.
  json resume(Scene& scene, std::string_view stage);
  // At a loop boundary: saves the scene and `loop_state` when the interval has passed, or
  // when SIGTERM arrived (harness/termination.hpp), and then throws Terminated.
  void boundary(const Scene& scene, std::string_view stage, const json& loop_state);
  // The point finished: its checkpoint is no longer needed.
  void discard();
  int saves() const { return saves_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::string path_;
  CheckpointIdentity id_;
  CheckpointInterval every_;
  Clock::time_point last_save_ = Clock::now();
  std::int64_t last_save_step_ = 0;
  std::string pending_stage_;
  json pending_loop_;
  std::string pending_scene_;
  int saves_ = 0;
};

}  // namespace cytosol::harness
