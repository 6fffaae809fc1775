#include "solver/mesh/atan2_octant.hpp"

namespace cytosol {

const std::array<double, 9> kAtanEighths = [] {
  std::array<double, 9> out{};
  for (int k = 0; k < 9; ++k) out[k] = std::atan(0.125 * k);
  return out;
}();

}  // namespace cytosol
