#include "harness/progress.hpp"

#include <cstdio>

#include "harness/checkpoint.hpp"
#include "harness/snapshot/snapshot_series.hpp"

namespace cytosol::harness {
namespace {
constexpr double kQuietFor_s = 3.0;
constexpr double kEvery_s = 5.0;
}  // namespace

PointCheckpoint& Progress::checkpoint() {
  static PointCheckpoint off;
  return checkpoint_ ? *checkpoint_ : off;
}

SnapshotSeries& Progress::snapshots() {
  static SnapshotSeries off{"", {}};
  return snapshots_ ? *snapshots_ : off;
}

void Progress::begin(std::int64_t total_steps) {
  total_ = total_steps;
  first_step_ = -1;
}

void Progress::update(std::int64_t step, Clock::time_point now) {
  if (!enabled_) return;
  if (first_step_ < 0) {
    first_step_ = step;
    start_ = last_ = now;
    return;
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < kQuietFor_s || std::chrono::duration<double>(now - last_).count() < kEvery_s)
    return;
  last_ = now;
  const double rate = static_cast<double>(step - first_step_) / elapsed;
  if (!(rate > 0.0)) return;
  if (total_ > 0)
    std::fprintf(stderr, "  %s step %lld/%lld, %.0f steps/s, %.0f s left (at most)\n",
                 label_.c_str(), static_cast<long long>(step), static_cast<long long>(total_), rate,
                 (total_ - step) / rate);
  else
    std::fprintf(stderr, "  %s step %lld, %.0f steps/s\n", label_.c_str(),
                 static_cast<long long>(step), rate);
}

}  // namespace cytosol::harness
