// A case's mesh_file: the cell is built from the file's nodes and triangles in place of the
// generator (so another code can run the very same mesh), and a file whose node count is not the
// case's is refused with the key and both counts.
#include <gtest/gtest.h>

#include "harness/case_file.hpp"
#include "harness/io/mesh_io.hpp"
#include "harness/protocols/cell_setup.hpp"
#include "scratch_dir.hpp"
#include "solver/mesh/make_sphere.hpp"

namespace {

using namespace cytosol;
using namespace cytosol::harness;

const std::string kSource = CYTOSOL_SOURCE_DIR;

class MeshFile : public ScratchDir {
 protected:
  Params params(const json& overrides) const {
    const References refs(kSource + "/reference");
    const Case c = load_case(kSource + "/cases/stokes_drag_box_sweep.json", refs);
    return Params(resolve_points(c, "quick", overrides).at(0), c.effects);
  }
};

TEST_F(MeshFile, TheFilesNodesAndTrianglesReplaceTheGenerators) {
  // A sphere the generator would not make for these keys: 304 nodes moved off the sphere.
  Mesh mesh = make_sphere(3.0, 304);
  for (auto& x : mesh.nodes) x *= 1.25;
  const auto file = (dir / "sphere.off").string();
  write_off(file, mesh);
  const Mesh read = sphere_mesh(params({{"mesh_file", file}}));
  ASSERT_EQ(read.nodes.size(), mesh.nodes.size());
  ASSERT_EQ(read.triangles.size(), mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) EXPECT_EQ(read.nodes[i], mesh.nodes[i]) << i;
  EXPECT_EQ(read.triangles, mesh.triangles);
  EXPECT_NE(sphere_mesh(params({})).nodes[0], read.nodes[0]);  // without the key: the generator's
}

TEST_F(MeshFile, ANodeCountOtherThanTheCasesIsRefused) {
  const auto file = (dir / "sphere.off").string();
  write_off(file, make_sphere(3.0, 162));
  try {
    (void)sphere_mesh(params({{"mesh_file", file}}));
    FAIL() << "a 162-node file was read for sphere_nodes 304";
  } catch (const BadInput& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("162 nodes"), std::string::npos) << m;
    EXPECT_NE(m.find("sphere_nodes = 304"), std::string::npos) << m;
  }
}

TEST_F(MeshFile, AMissingFileNamesTheKey) {
  try {
    (void)sphere_mesh(params({{"mesh_file", (dir / "none.off").string()}}));
    FAIL() << "a missing file was read";
  } catch (const BadInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mesh_file: ", 0), 0u) << e.what();
  }
}

}  // namespace
