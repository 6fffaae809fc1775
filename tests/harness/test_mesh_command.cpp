// `cytosol mesh`: usage errors return 2, a good call writes and reports.
//
// As test_mesh_io.cpp: compiled in here until it moves to tests/harness.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "harness/io/mesh_io.hpp"
#include "harness/mesh_command.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string out, err;
};

Outcome run(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int status = mesh_command(args, out, err);
  return {status, out.str(), err.str()};
}

using MeshCommand = ScratchDir;

TEST_F(MeshCommand, WritesThePaperSphereAsOffAndReportsIt) {
  const Outcome r =
      run({"sphere", "--nodes", "304", "--radius", "3", "--out", (dir / "s.off").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("nodes 304\ntriangles 604\nmean_edge_um 0.67"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("area_um2 "), std::string::npos);
  EXPECT_NE(r.out.find("volume_um3 "), std::string::npos);
  EXPECT_EQ(read_off(dir / "s.off").nodes.size(), 304u);
}

TEST_F(MeshCommand, WritesTheRbcAsAPyOifPairByDefault) {
  const Outcome r = run({"rbc", "--out", (dir / "rbc1002").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("nodes 1002\ntriangles 2000\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("written " + (dir / "rbc1002triangles.dat").string()), std::string::npos);
  EXPECT_EQ(read_mesh(dir / "rbc1002").triangles.size(), 2000u);
}

TEST_F(MeshCommand, WritesVtk) {
  EXPECT_EQ(run({"sphere", "--out", (dir / "s.vtk").string()}).status, 0);
  EXPECT_TRUE(fs::exists(dir / "s.vtk"));
}

TEST(MeshCommandUsage, BadCallsReturn2WithAReason) {
  const std::pair<std::vector<std::string>, std::string> bad[] = {
      {{}, "missing shape"},
      {{"cube", "--out", "x.off"}, "unknown shape 'cube'"},
      {{"sphere"}, "--out FILE is required"},
      {{"sphere", "--nodes"}, "--nodes needs a value"},
      {{"sphere", "--nodes", "many", "--out", "x.off"}, "--nodes expects an integer"},
      {{"sphere", "--nodes", "5", "--out", "x.off"}, "at least 12 nodes"},
      {{"sphere", "--radius", "-1", "--out", "x.off"}, "--radius expects a length > 0"},
      {{"rbc", "--colour", "red", "--out", "x.off"}, "unknown option '--colour'"},
  };
  for (const auto& [args, reason] : bad) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("usage:"), std::string::npos);
  }
}

TEST(MeshCommandUsage, HelpPrintsUsage) {
  const Outcome r = run({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("usage: cytosol mesh", 0), 0u);
}

TEST(MeshCommandUsage, UnwritableOutputReturns1) {
  const Outcome r = run({"sphere", "--out", "/proc/cytosol_no_such_dir/s.off"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cytosol::harness
