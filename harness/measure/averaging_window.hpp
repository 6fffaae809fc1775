#pragma once
// The averaging window of a protocol that measures a stationary state by sampling it, defined
// once: warmup_steps before the window, average_steps in it, a sample every sample_every
// steps, and (where the protocol has the key) the blocks of the standard errors (block_mean.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "harness/protocol.hpp"

namespace cytosol::harness {

struct AveragingDefaults {
  std::int64_t warmup_steps;
  std::int64_t average_steps;
  std::int64_t min_average_steps;  // the fewest the window may hold
  std::int64_t sample_every;
  std::string sampled;        // what a sample reads, for the docs: "the profile"
  std::optional<int> blocks;  // nullopt: no blocks key
};
std::vector<KeySpec> averaging_parameters(const AveragingDefaults& defaults);

struct AveragingWindow {
  std::int64_t warmup, average, every;
};
AveragingWindow averaging_window(const Params& p);

}  // namespace cytosol::harness
