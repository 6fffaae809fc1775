#pragma once
// Progress of a long run on stderr: steps, rate, time left. Silent for runs
// shorter than a few seconds, and at most one line every few seconds.
#include <chrono>
#include <cstdint>
#include <string>

namespace cytosol::harness {

class PointCheckpoint;
class SnapshotSeries;

class Progress {
 public:
  explicit Progress(std::string label = {}, bool enabled = true)
      : label_(std::move(label)), enabled_(enabled) {}
  void set_label(std::string label) { label_ = std::move(label); }
  using Clock = std::chrono::steady_clock;
  // Starts a stage of `total_steps` (0 when unknown). Its clock starts at the first
  // update, so that a run resumed at a checkpoint's step counts only the steps it ran.
  void begin(std::int64_t total_steps);
  void update(std::int64_t step) { update(step, Clock::now()); }
  void update(std::int64_t step, Clock::time_point now);
  // The runner's in-point checkpoint (harness/checkpoint.hpp); an inert one when unset.
  void set_checkpoint(PointCheckpoint* c) { checkpoint_ = c; }
  PointCheckpoint& checkpoint();
  // The runner's snapshots of the point (harness/snapshot); an inert series when unset.
  void set_snapshots(SnapshotSeries* s) { snapshots_ = s; }
  SnapshotSeries& snapshots();

 private:
  std::string label_;
  bool enabled_;
  PointCheckpoint* checkpoint_ = nullptr;
  SnapshotSeries* snapshots_ = nullptr;
  std::int64_t total_ = 0;
  std::int64_t first_step_ = -1;  // the stage's first update; -1 before it
  Clock::time_point start_{}, last_{};
};

}  // namespace cytosol::harness
