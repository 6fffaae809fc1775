#pragma once
// VTK's XML formats, as much as the snapshots need: PolyData (.vtp), ImageData (.vti) and
// the Collection (.pvd) that makes a series of them an animation in ParaView.
//
// Arrays are written inline as format="binary": base64 of a UInt64 byte count followed by
// the little-endian values (VTK file version 1.0, header_type UInt64), each base64-encoded
// on its own as VTK's own writer does. VTK 9.1's readers accept it; the file stays text
// (a valid XML document, unlike the appended raw format), exact for Float64 (no decimal
// round trip) and 4/3 of the raw size, a third of ASCII's.
#include <array>
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "solver/core/vec.hpp"

namespace cytosol::harness::vtk {

// A named array of tuples; Float32 halves the size where 7 digits are plenty.
struct DataArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // components per tuple, tuple after tuple
  bool float32 = false;
};
DataArray scalars(std::string name, std::vector<double> values, bool float32 = true);
DataArray vectors(std::string name, std::span<const Vec3> values, bool float32 = true);

// Points and cells of one kind: vertices (1 point each), lines (2) or triangles (3).
struct PolyData {
  enum class Cells { verts, lines, polys };
  std::vector<Vec3> points;
  Cells kind = Cells::verts;
  std::vector<std::int64_t> connectivity;  // points of cell 0, then of cell 1, ...
  std::vector<DataArray> point_data, cell_data;
};
// Vertices, one per point: how ParaView shows a cloud of points.
std::vector<std::int64_t> one_vertex_per_point(std::size_t n);

// Point data on a block of a regular grid: node (i, j, k) of the grid sits at
// origin + spacing * (i, j, k); the block holds nodes lo[a] <= i_a <= hi[a].
struct ImageData {
  Vec3 origin = Vec3::Zero();
  double spacing = 1.0;
  std::array<int, 3> lo{}, hi{};
  std::vector<DataArray> point_data;  // x fastest, then y, then z
};

struct CollectionEntry {
  double time;
  int part;
  std::string name;  // the block's name in ParaView
  std::string file;  // relative to the collection file
};

// Each throws std::invalid_argument when an array's size does not fit the points or cells.
void write(std::ostream& out, const PolyData& data);
void write(std::ostream& out, const ImageData& data);
void write(std::ostream& out, std::span<const CollectionEntry> collection);

}  // namespace cytosol::harness::vtk
