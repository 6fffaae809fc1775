#include "solver/fluid/point_stencils.hpp"

namespace cytosol {

int PointStencils::set_slabs(int nz, bool periodic_z) {
  const int slabs = (nz + slab_layers - 1) / slab_layers;
  wraps_odd_ = periodic_z && slabs > 1 && slabs % 2 == 1;
  slab_begin_.resize(slabs + 1);
  return slabs;
}

int PointStencils::colour(int slab) const {
  return wraps_odd_ && slab == slabs() - 1 ? 2 : slab % 2;
}

}  // namespace cytosol
