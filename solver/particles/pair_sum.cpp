#include "solver/particles/pair_sum.hpp"

namespace cytosol::particles {

void PairSum::scatter(const NeighbourList& list, std::span<Vec3> f_points) {
  const auto chunks = list.chunks();
  const std::size_t n = list.size();
  // For each chunk t, the chunks whose windows reach into t's own slots, in chunk order.
  std::vector<std::vector<std::size_t>> sources(chunks.size());
  for (std::size_t t = 0; t < chunks.size(); ++t)
    for (std::size_t s = 0; s < chunks.size(); ++s) {
      const auto& w = chunks[s];
      if (w.window_size > 0 && chunks[t].last > chunks[t].first &&
          (w.window_index(chunks[t].first, n) < w.window_size ||
           (w.window_begin >= chunks[t].first && w.window_begin < chunks[t].last)))
        sources[t].push_back(s);
    }
  f_slot_.resize(n);
  const auto nc = static_cast<std::ptrdiff_t>(chunks.size());
#pragma omp parallel for schedule(dynamic, 1) if (nc > 1)
  for (std::ptrdiff_t t = 0; t < nc; ++t) {
    for (std::uint32_t k = chunks[t].first; k < chunks[t].last; ++k) {
      Vec3 sum = Vec3::Zero();
      for (std::size_t s : sources[t]) {
        const std::uint32_t at = chunks[s].window_index(k, n);
        if (at < chunks[s].window_size) sum += buffer_[s][at];
      }
      f_slot_[k] = sum;
    }
  }
  const auto slot_of = list.slot_of();
  const auto np = static_cast<std::ptrdiff_t>(f_points.size());
#pragma omp parallel for schedule(static) if (np >= kParallelFrom)
  for (std::ptrdiff_t i = 0; i < np; ++i) f_points[i] += f_slot_[slot_of[i]];
}

}  // namespace cytosol::particles
