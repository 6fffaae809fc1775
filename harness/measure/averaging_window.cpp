#include "harness/measure/averaging_window.hpp"

namespace cytosol::harness {

std::vector<KeySpec> averaging_parameters(const AveragingDefaults& d) {
  std::vector<KeySpec> keys = {
      integer("warmup_steps", d.warmup_steps, "steps before averaging", 0, 1e9),
      integer("average_steps", d.average_steps, "steps averaged over", double(d.min_average_steps),
              1e9),
      integer("sample_every", d.sample_every, "steps between samples of " + d.sampled, 1, 1e9)};
  if (d.blocks)
    keys.push_back(integer("blocks", *d.blocks, "blocks of the standard errors", 2, 1e6));
  return keys;
}

AveragingWindow averaging_window(const Params& p) {
  return {.warmup = p.integer("warmup_steps"),
          .average = p.integer("average_steps"),
          .every = p.integer("sample_every")};
}

}  // namespace cytosol::harness
