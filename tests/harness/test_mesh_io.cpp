// Mesh files: round trips and bad input.
//
// These belong with the harness tests (tests/harness, linked to cytosol_harness);
// until they move there the sources are compiled in here.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "harness/io/mesh_io.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "tests/harness/scratch_dir.hpp"

namespace cytosol::harness {
namespace {

namespace fs = std::filesystem;

class MeshFiles : public ScratchDir {
 protected:
  fs::path file(const std::string& name, const std::string& content) const {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
  // The reader's message for a bad OFF file.
  std::string off_error(const std::string& content) const {
    try {
      read_off(file("bad.off", content));
    } catch (const MeshFileError& e) {
      return e.what();
    }
    return "no error";
  }
};

void expect_identical(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.triangles, b.triangles);
  for (std::size_t i = 0; i < a.nodes.size(); ++i) ASSERT_EQ(a.nodes[i], b.nodes[i]) << i;
}

TEST_F(MeshFiles, OffRoundTripIsExact) {
  const Mesh m = make_rbc();
  write_off(dir / "rbc.off", m);
  expect_identical(read_off(dir / "rbc.off"), m);
  expect_identical(read_mesh(dir / "rbc.off"), m);
}

TEST_F(MeshFiles, PyOifRoundTripIsExactWithTheGroupsFileNames) {
  const Mesh m = make_sphere(3.0, 304);
  const auto written = write_mesh(dir / "sphere304", m);
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0], dir / "sphere304nodes.dat");
  EXPECT_EQ(written[1], dir / "sphere304triangles.dat");
  expect_identical(read_mesh(dir / "sphere304"), m);
}

TEST_F(MeshFiles, ReadsOffWithCommentsCountsOnTheHeaderAndFaceColours) {
  const Mesh m = read_off(file("t.off",
                               "OFF 4 4 6  # counts here\n# a comment\n0 0 0\n1 0 0\r\n0 1 0\n"
                               "0 0 +1\n3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n\n3 1 2 3\n"));
  EXPECT_EQ(m.nodes.size(), 4u);
  EXPECT_EQ(m.nodes[3], Vec3(0, 0, 1));
  EXPECT_EQ(m.triangles[0], (Triangle{0, 2, 1}));
}

TEST_F(MeshFiles, WritesLegacyVtkPolydata) {
  write_mesh(dir / "s.vtk", make_sphere(1.0, 42));
  std::ifstream in(dir / "s.vtk");
  std::string all((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(all.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  EXPECT_NE(all.find("DATASET POLYDATA\nPOINTS 42 double\n"), std::string::npos);
  EXPECT_NE(all.find("POLYGONS 80 320\n3 "), std::string::npos);
  EXPECT_THROW(read_mesh(dir / "s.vtk"), MeshFileError);
}

TEST_F(MeshFiles, BadOffNamesFileLineAndProblem) {
  const std::string p = (dir / "bad.off").string();
  EXPECT_EQ(off_error(""), p + ": empty, expected the OFF header");
  EXPECT_EQ(off_error("PLY\n"), p + ":1: expected the OFF header, found 'PLY'");
  EXPECT_EQ(off_error("OFF\n-3 1 0\n"), p + ":2: node count -3 outside [1, 100000000]");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0\n"),
            p + ":4: expected 3 coordinates, found 2 values");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 x\n"), p + ":4: expected a finite number, found 'x'");
  EXPECT_EQ(off_error("OFF\n3 1\n0 0 0\n1 0 nan\n"),
            p + ":4: expected a finite number, found 'nan'");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n"),
            p + ":6: only triangles are supported, face has 4 nodes");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
            p + ":6: node index 3 outside [0, 2]");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"),
            p + ":6: triangle repeats a node");
  EXPECT_EQ(off_error("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
            p + ": ends after 1 of 2 faces");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n9 9 9\n"),
            p + ":7: unexpected content after the last face");
  EXPECT_EQ(off_error("OFF\n999999999999 1\n"),
            p + ":2: node count 999999999999 outside [1, 100000000]");
}

TEST_F(MeshFiles, GarbageNeverCrashes) {
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 7919) % 256);
  EXPECT_THROW(read_off(file("junk.off", junk)), MeshFileError);
  EXPECT_THROW(read_off(file("j2.off", "OFF\n3 1 0\n" + junk)), MeshFileError);
  file("jnodes.dat", junk);
  file("jtriangles.dat", junk);
  EXPECT_THROW(read_mesh(dir / "j"), MeshFileError);
}

TEST_F(MeshFiles, BadPyOifNamesFileAndLine) {
  file("pnodes.dat", "0 0 0\n1 0 0\n0 1 0\n");
  file("ptriangles.dat", "0 1 2\n0 1 5\n");
  try {
    read_mesh(dir / "p");
    FAIL();
  } catch (const MeshFileError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "ptriangles.dat").string() + ":2: node index 5 outside [0, 2]");
  }
  EXPECT_THROW(read_mesh(dir / "missing"), MeshFileError);
  file("enodes.dat", "# nothing\n");
  file("etriangles.dat", "0 1 2\n");
  EXPECT_THROW(read_mesh(dir / "e"), MeshFileError);
}

TEST_F(MeshFiles, CreatesFoldersAndLeavesNoTemporary) {
  write_off(dir / "new" / "m.off", make_sphere(1.0, 12));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "new"), {}), 1);
}

TEST_F(MeshFiles, UnwritableFileIsAnError) {
  EXPECT_THROW(write_off("/proc/cytosol_no_such_dir/m.off", make_sphere(1.0, 12)), MeshFileError);
}

}  // namespace
}  // namespace cytosol::harness
