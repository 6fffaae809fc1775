// seeding_file for every DP scene (harness/protocols/dp_setup.hpp): a seeding kept is read back
// instead of seeded again, so the suspension around the dragged sphere, the plates and the cell
// start from the positions the ESPResSo peer reads.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "harness/case_file.hpp"
#include "harness/protocols/dp_setup.hpp"
#include "harness/protocols/drag_setup.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

namespace fs = std::filesystem;

class DpSeedingFile : public ScratchDir {
 protected:
  Params params(const std::string& file) const {
    return Params(json{{"r_h_um", 0.5}, {"phi", 0.2}, {"seed", 7}, {"seeding_file", file}}, {});
  }
  // A seeding made by hand, counting how often it is made.
  particles::Seeding made() {
    ++calls;
    return {.r_h_um = 0.5,
            .phi = 0.2,
            .box = Domain{Vec3::Constant(4.0), {true, true, false}},
            .seed = 7,
            .c_star_um = 0.0,
            .x = {Vec3(1.0, 2.0, 3.0), Vec3(0.25, 0.5, 0.125 * double(calls))}};
  }
  int calls = 0;
};

TEST_F(DpSeedingFile, AKeptSeedingIsReadInsteadOfSeededAgain) {
  const std::string file = (dir / "dps.txt").string();
  const particles::Seeding first = saved_or_seeded(params(file), 0.0, [&] { return made(); });
  ASSERT_TRUE(fs::exists(file));
  const particles::Seeding again = saved_or_seeded(params(file), 0.0, [&] { return made(); });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(again.x, first.x);
}

TEST_F(DpSeedingFile, WithoutAFileEveryRunSeedsAndNothingIsWritten) {
  saved_or_seeded(params(""), 0.0, [&] { return made(); });
  saved_or_seeded(params(""), 0.0, [&] { return made(); });
  EXPECT_EQ(calls, 2);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(DpSeedingFile, AFileMadeWithAnotherCutoffIsRefusedByName) {
  const std::string file = (dir / "dps.txt").string();
  saved_or_seeded(params(file), 0.0, [&] { return made(); });
  try {
    saved_or_seeded(params(file), 0.625, [&] { return made(); });
    FAIL() << "a seeding relaxed without a membrane was taken for one at c* 0.625 um";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("seeding_file " + file), std::string::npos) << e.what();
  }
}

TEST_F(DpSeedingFile, TheSuspensionAroundTheSphereStartsFromTheKeptSeeding) {
  const std::string source = CYTOSOL_SOURCE_DIR;
  const References refs(source + "/reference");
  const Case c = load_case(source + "/cases/drag_in_suspension.json", refs);
  const auto points = resolve_points(
      c, "quick", {{"box_um", 12}, {"seeding_file", (dir / "suspension.txt").string()}});
  const Params p(points.at(0), c.effects);
  auto dps = [&](int& relax_iterations) {
    Scene scene;
    DraggedSphere d = add_dragged_sphere(scene, p);
    const SphereInSuspension s = add_suspension_around_sphere(scene, d, p);
    relax_iterations = s.relaxed.iterations;
    return scene.world.points[s.dp_set].x;
  };
  int seeded = 0, read = 0;
  const auto first = dps(seeded);
  const auto again = dps(read);
  EXPECT_GT(seeded, 0);
  EXPECT_EQ(read, 0);  // read, not relaxed again
  EXPECT_EQ(again, first);
}

}  // namespace
}  // namespace cytosol::harness
