#include "solver/coupling/implicit_friction.hpp"

#include <algorithm>

namespace cytosol {

void NodeLoad::clear(const Box& box) { load_.assign(static_cast<std::size_t>(box.nodes()), 0.0); }

void NodeLoad::add(const Box& box, const PointStencils& at, double gamma_pg_us, bool threads) {
  at.for_each_by_slab(threads, [&](std::size_t k, std::size_t) {
    at.stencil(k).for_each_corner(
        [&](int i, int j, int l, double w) { load_[box.node(i, j, l)] += w * gamma_pg_us; });
  });
}

double NodeLoad::heaviest(const Box& box, const PointStencil& s) const {
  double k = 0.0;
  s.for_each_corner([&](int i, int j, int l, double w) {
    if (w > 0.0) k = std::max(k, load_[box.node(i, j, l)]);
  });
  return k;
}

double NodeLoad::heaviest() const {
  return load_.empty() ? 0.0 : *std::max_element(load_.begin(), load_.end());
}

}  // namespace cytosol
