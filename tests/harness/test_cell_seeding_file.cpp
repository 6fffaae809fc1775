// A cell's seeding_file (harness/protocols/cytosol_setup.hpp): reused only when it was made
// as the case makes it, refused with the file's name otherwise.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "harness/protocol.hpp"
#include "harness/protocols/cytosol_setup.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

namespace fs = std::filesystem;

class CellSeedingFile : public ScratchDir {
 protected:
  // A 2 um sphere at phi 0.3 holds about 300 DPs of r_h 0.2 um: seeded in a second.
  Params params(int seed, double c_star_r_h) const {
    return Params(json{{"r_h_um", 0.2},
                       {"phi", 0.3},
                       {"seed", seed},
                       {"c_star_r_h", c_star_r_h},
                       {"seeding_file", (dir / "cell.txt").string()}},
                  {});
  }
  // The BadInput message for reading the file with p.
  std::string refusal(const Params& p) const {
    particles::Overlap overlap;
    try {
      cell_seeding(p, mesh_, overlap);
    } catch (const BadInput& e) {
      return e.what();
    }
    return "no error";
  }

  Mesh mesh_ = make_sphere(2.0, 1002);
};

TEST_F(CellSeedingFile, IsWrittenThenReadBackAsItWas) {
  particles::Overlap first, again;
  const particles::Seeding made = cell_seeding(params(3, 2.0), mesh_, first);
  ASSERT_TRUE(fs::exists(dir / "cell.txt"));
  EXPECT_EQ(made.c_star_um, 0.4);
  const particles::Seeding read = cell_seeding(params(3, 2.0), mesh_, again);
  EXPECT_EQ(read.x, made.x);
  EXPECT_EQ(again.n_pairs, first.n_pairs);
}

TEST_F(CellSeedingFile, MadeWithAnotherSeedOrCutoffIsRefused) {
  particles::Overlap overlap;
  cell_seeding(params(3, 2.0), mesh_, overlap);
  const std::string seed = refusal(params(4, 2.0));
  EXPECT_NE(seed.find("seeding_file " + (dir / "cell.txt").string()), std::string::npos) << seed;
  EXPECT_NE(seed.find("seed = 3"), std::string::npos) << seed;
  EXPECT_NE(seed.find("seed = 4"), std::string::npos) << seed;
  const std::string cutoff = refusal(params(3, 1.7));
  EXPECT_NE(cutoff.find("c* = 0.400000 um"), std::string::npos) << cutoff;
  EXPECT_NE(cutoff.find("c* = 0.340000 um"), std::string::npos) << cutoff;
}

}  // namespace
}  // namespace cytosol::harness
