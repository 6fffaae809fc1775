#include "solver/fluid/point_stencils.hpp"

namespace cytosol {

void PointStencils::group_by_slab(int ny, int nz, bool periodic_z) {
  const int slabs = (nz + slab_layers - 1) / slab_layers;
  wraps_odd_ = periodic_z && slabs > 1 && slabs % 2 == 1;
  const auto bucket = [ny](const PointStencil& s) {
    return static_cast<std::size_t>(s.axis[2].lo / slab_layers) * ny + s.axis[1].lo;
  };
  // A stable counting sort by (slab, row): each bucket keeps the caller's order.
  next_.assign(std::size_t(slabs) * ny + 1, 0);
  for (const PointStencil& s : by_point_) ++next_[bucket(s) + 1];
  for (std::size_t b = 1; b < next_.size(); ++b) next_[b] += next_[b - 1];
  slab_begin_.resize(slabs + 1);
  for (int slab = 0; slab <= slabs; ++slab) slab_begin_[slab] = next_[std::size_t(slab) * ny];
  sorted_.resize(by_point_.size());
  point_.resize(by_point_.size());
  for (std::size_t p = 0; p < by_point_.size(); ++p) {
    const std::size_t k = next_[bucket(by_point_[p])]++;
    sorted_[k] = by_point_[p];
    point_[k] = p;
  }
}

int PointStencils::colour(int slab) const {
  return wraps_odd_ && slab == slabs() - 1 ? 2 : slab % 2;
}

}  // namespace cytosol
