// The VTK XML writer's own rules; tests/snapshots reads its files back with VTK.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "harness/snapshot/vtk_xml.hpp"

using namespace cytosol;
using namespace cytosol::harness;

namespace {
vtk::PolyData one_triangle() {
  vtk::PolyData d;
  d.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  d.kind = vtk::PolyData::Cells::polys;
  d.connectivity = {0, 1, 2};
  return d;
}
}  // namespace

TEST(VtkXml, WritesTheByteCountThenTheValuesEachInBase64) {
  vtk::PolyData d = one_triangle();
  d.cell_data.push_back(vtk::scalars("area_ratio", {1.0}, false));
  std::ostringstream out;
  vtk::write(out, d);
  // 8 bytes (UInt64 8) then the double 1.0, little-endian: as VTK's own writer encodes them.
  EXPECT_NE(out.str().find("Name=\"area_ratio\" NumberOfComponents=\"1\" format=\"binary\">"
                           "CAAAAAAAAAA=AAAAAAAA8D8=</DataArray>"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("NumberOfPoints=\"3\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
                           "NumberOfStrips=\"0\" NumberOfPolys=\"1\""),
            std::string::npos);
}

TEST(VtkXml, RefusesAnArrayThatDoesNotFitItsPointsOrCells) {
  vtk::PolyData d = one_triangle();
  d.point_data.push_back(vtk::scalars("overlaps", {1.0, 2.0}));
  std::ostringstream out;
  try {
    vtk::write(out, d);
    FAIL() << "accepted 2 values for 3 points";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("array overlaps has 2 values, expected 1 per point for 3"),
              std::string::npos)
        << e.what();
  }
}

TEST(VtkXml, RefusesACellNamingAPointItDoesNotHave) {
  vtk::PolyData d = one_triangle();
  d.connectivity = {0, 1, 3};
  std::ostringstream out;
  EXPECT_THROW(vtk::write(out, d), std::invalid_argument);
}

TEST(VtkXml, ASlabIsOneLayerOfTheWholeGridsIndices) {
  vtk::ImageData d;
  d.origin = Vec3::Constant(0.5);
  d.hi = {3, 2, 4};
  d.lo = {0, 0, 4};
  d.point_data.push_back(vtk::scalars("density_pg_um3", std::vector<double>(4 * 3, 1.0)));
  std::ostringstream out;
  vtk::write(out, d);
  EXPECT_NE(out.str().find("WholeExtent=\"0 3 0 2 4 4\" Origin=\"0.5 0.5 0.5\""), std::string::npos)
      << out.str();
}
