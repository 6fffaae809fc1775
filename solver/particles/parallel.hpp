#pragma once
#include <cstddef>

namespace cytosol::particles {

// Loops over fewer points run serially: a parallel region costs more than they do, much
// more on a busy machine (the 130-DP relaxations of Table 3).
inline constexpr std::ptrdiff_t kParallelFrom = 4096;

}  // namespace cytosol::particles
