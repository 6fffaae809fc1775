#include "solver/particles/pair_sum.hpp"

namespace cytosol::particles {

void PairSum::scatter(const NeighbourList& list, std::span<Vec3> f_points) const {
  const auto chunks = list.chunks();
  const auto order = list.order();
  // For each chunk t, the first chunk whose buffer reaches into t's slots; buffers only
  // reach forward, so the chunks adding to a slot of t are lowest[t] .. t.
  std::vector<std::size_t> lowest(chunks.size());
  for (std::size_t t = 0, s = 0; t < chunks.size(); ++t) {
    while (s < t && (chunks[s].last == chunks[s].first || chunks[s].highest < chunks[t].first)) ++s;
    lowest[t] = s;
  }
  const auto nc = static_cast<std::ptrdiff_t>(chunks.size());
#pragma omp parallel for schedule(dynamic, 1) if (nc > 1)
  for (std::ptrdiff_t t = 0; t < nc; ++t) {
    for (std::uint32_t k = chunks[t].first; k < chunks[t].last; ++k) {
      Vec3 sum = Vec3::Zero();
      for (std::size_t s = lowest[t]; s <= static_cast<std::size_t>(t); ++s)
        if (k >= chunks[s].first && k <= chunks[s].highest && chunks[s].last > chunks[s].first)
          sum += buffer_[s][k - chunks[s].first];
      f_points[order[k]] += sum;
    }
  }
}

}  // namespace cytosol::particles
