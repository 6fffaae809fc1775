// Seeding files (harness/io/seeding_io.hpp). Belongs with the harness tests: it needs
// cytosol_harness, which test_particles does not link.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness/io/seeding_io.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

namespace fs = std::filesystem;

class SeedingFile : public ScratchDir {
 protected:
  std::string path(const char* name) const { return (dir / name).string(); }
  std::string with(const char* name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  // The error read_seeding throws for `text`.
  std::string error_for(const std::string& text) const {
    try {
      read_seeding(with("bad.txt", text));
    } catch (const SeedingFileError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(SeedingFile, RoundTripsToTheBit) {
  const Domain box{Vec3(2.0, 2.0, 3.0), {true, false, false}};
  const auto rep = particles::run_replication(box, 0.45, particles::paper_relaxation(0.2), 5);
  write_seeding(path("s.txt"), rep.seeding);
  const particles::Seeding back = read_seeding(path("s.txt"));
  EXPECT_EQ(back.x, rep.seeding.x);
  EXPECT_EQ(back.r_h_um, 0.2);
  EXPECT_EQ(back.phi, 0.45);
  EXPECT_EQ(back.seed, 5u);
  EXPECT_EQ(back.c_star_um, 0.0);  // a box seeding: no membrane
  EXPECT_EQ(back.box.length_um, box.length_um);
  EXPECT_EQ(back.box.periodic, box.periodic);
  for (const auto& e : fs::directory_iterator(dir))  // the temporary is gone
    EXPECT_EQ(e.path().filename(), "s.txt");
}

TEST_F(SeedingFile, ErrorsNameTheFileAndTheLine) {
  const std::string head =
      "# cytosol-seeding v2 r_h_um=0.2 phi=0.4 box_um=2,2,2 periodic=1,0,0 seed=1 c_star_um=0 "
      "n=2\n";
  EXPECT_NE(error_for("hello\n").find("bad.txt:1: not a seeding file"), std::string::npos);
  EXPECT_NE(
      error_for(head + "0 1 1\n0.5 x 1\n").find("bad.txt:3: expected a number for y, got 'x'"),
      std::string::npos);
  EXPECT_NE(error_for(head + "0 1 1\n").find("bad.txt:2: found 1 positions, the header says n = 2"),
            std::string::npos);
  EXPECT_NE(error_for(head + "0 1 1\n1 1 1\n1 1 1\n").find("bad.txt:4: more positions"),
            std::string::npos);
  EXPECT_NE(error_for(head + "0 1 1\n1 2.5 1\n").find("bad.txt:3: y = 2.5 lies outside"),
            std::string::npos);
  EXPECT_NE(error_for(head + "0 1 1 4\n1 1 1\n").find("bad.txt:2: expected three numbers"),
            std::string::npos);
  EXPECT_NE(error_for("# cytosol-seeding v2 r_h_um=0.2 phi=0.4 box_um=2,2 periodic=1,0,0 seed=1 "
                      "c_star_um=0 n=0\n")
                .find("box_um needs three"),
            std::string::npos);
  EXPECT_NE(
      error_for("# cytosol-seeding v2 r_h_um=0.2 phi=0.4 box_um=2,2,2 seed=1 c_star_um=0 n=0\n")
          .find("missing header key periodic"),
      std::string::npos);
  EXPECT_NE(error_for("# cytosol-seeding v2 r_h_um=-1 phi=0.4 box_um=2,2,2 periodic=1,1,1 seed=1 "
                      "c_star_um=0 n=0\n")
                .find("r_h_um must be > 0"),
            std::string::npos);
  EXPECT_NE(error_for("# cytosol-seeding v2 r_h_um=0.2 phi=0.4 box_um=2,2,2 periodic=1,1,1 seed=1 "
                      "c_star_um=-0.4 n=0\n")
                .find("c_star_um must be >= 0"),
            std::string::npos);
  EXPECT_THROW(read_seeding(path("missing.txt")), SeedingFileError);
}

TEST_F(SeedingFile, AV1FileWithoutTheCutoffIsRefusedWithTheCure) {
  const std::string v1 =
      "# cytosol-seeding v1 r_h_um=0.2 phi=0.4 box_um=2,2,2 periodic=1,0,0 seed=1 n=1\n0 1 1\n";
  EXPECT_NE(error_for(v1).find("bad.txt:1: a v1 seeding file, which does not record c_star_um"),
            std::string::npos)
      << error_for(v1);
}

TEST_F(SeedingFile, AHugeCountInTheHeaderIsACountMismatchNotAnAllocation) {
  // A ci/fuzz finding: the header's n went straight into reserve().
  const std::string text =
      "# cytosol-seeding v2 r_h_um=0.2 phi=0.45 box_um=2,2,2 periodic=1,0,0 seed=42 c_star_um=0 "
      "n=2333333333335\n"
      "0 1 1\n";
  EXPECT_NE(error_for(text).find("found 1 positions, the header says n = 2333333333335"),
            std::string::npos)
      << error_for(text);
}

}  // namespace
}  // namespace cytosol::harness
