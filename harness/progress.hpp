#pragma once
// Progress of a long run on stderr: steps, rate, time left. Silent for runs
// shorter than a few seconds, and at most one line every few seconds.
#include <chrono>
#include <cstdint>
#include <string>

namespace cytosol::harness {

class PointCheckpoint;

class Progress {
 public:
  explicit Progress(std::string label = {}, bool enabled = true)
      : label_(std::move(label)), enabled_(enabled) {}
  void set_label(std::string label) { label_ = std::move(label); }
  // Starts timing a stage of `total_steps` (0 when unknown).
  void begin(std::int64_t total_steps);
  void update(std::int64_t step);
  // The runner's in-point checkpoint (harness/checkpoint.hpp); an inert one when unset.
  void set_checkpoint(PointCheckpoint* c) { checkpoint_ = c; }
  PointCheckpoint& checkpoint();

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  bool enabled_;
  PointCheckpoint* checkpoint_ = nullptr;
  std::int64_t total_ = 0;
  Clock::time_point start_{}, last_{};
};

}  // namespace cytosol::harness
