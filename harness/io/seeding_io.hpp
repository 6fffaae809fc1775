#pragma once
// DP seeding files: a relaxed seeding saved for reuse (Section 4, "the resulting equilibrium
// positions are saved and used later ... as initial seedings"). Plain text:
//
//   # cytosol-seeding v2 r_h_um=0.2 phi=0.45 box_um=2,2,2 periodic=1,0,0 seed=42 c_star_um=0 n=107
//   0.8151932519488853 1.0327064097765707 0.2941005389396367
//   ...                                   (n lines of x y z in um)
//
// c_star_um is the cutoff of the membrane repulsion the DPs were relaxed against (0: none).
// v1 files, which lack it, are refused: a seeding is a cache, and reseeding rebuilds it.
// Numbers are written shortest-exact (std::to_chars), so a read gives the same bits.
// Written to a temporary and renamed (harness/io/atomic_file.hpp): never a half file.
#include <stdexcept>
#include <string>

#include "solver/particles/seeding.hpp"

namespace cytosol::harness {

// A file that cannot be read as a seeding; the message names the file and the line.
struct SeedingFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void write_seeding(const std::string& path, const particles::Seeding& seeding);

// Checks the header (all keys, r_h_um > 0, 0 <= phi < 1, c_star_um >= 0, box edges > 0), the count
// of position lines against n, finite positions, and positions within [0, L] on bounded axes.
particles::Seeding read_seeding(const std::string& path);

}  // namespace cytosol::harness
