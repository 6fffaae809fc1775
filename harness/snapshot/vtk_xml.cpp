#include "harness/snapshot/vtk_xml.hpp"

#include <bit>
#include <cstring>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace cytosol::harness::vtk {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the files say byte_order=\"LittleEndian\"");

void base64(std::ostream& out, std::span<const unsigned char> bytes) {
  static constexpr char digits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = unsigned(bytes[i]) << 16 | unsigned(bytes[i + 1]) << 8 | bytes[i + 2];
    out << digits[v >> 18] << digits[v >> 12 & 63] << digits[v >> 6 & 63] << digits[v & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const unsigned v = unsigned(bytes[i]) << 16 | (rest == 2 ? unsigned(bytes[i + 1]) << 8 : 0u);
    out << digits[v >> 18] << digits[v >> 12 & 63] << (rest == 2 ? digits[v >> 6 & 63] : '=')
        << '=';
  }
}

// The byte count, then the values, each encoded on its own.
template <class T>
void binary(std::ostream& out, const std::vector<T>& values) {
  const std::uint64_t n = values.size() * sizeof(T);
  base64(out, {reinterpret_cast<const unsigned char*>(&n), sizeof n});
  base64(out, {reinterpret_cast<const unsigned char*>(values.data()), n});
}

template <class T>
void data_array(std::ostream& out, const char* type, const std::string& name, int components,
                const std::vector<T>& values) {
  out << "<DataArray type=\"" << type << "\"";
  if (!name.empty()) out << " Name=\"" << name << "\"";
  out << " NumberOfComponents=\"" << components << "\" format=\"binary\">";
  binary(out, values);
  out << "</DataArray>\n";
}

void data_array(std::ostream& out, const DataArray& a) {
  if (a.float32)
    data_array(out, "Float32", a.name, a.components,
               std::vector<float>(a.values.begin(), a.values.end()));
  else
    data_array(out, "Float64", a.name, a.components, a.values);
}

void arrays(std::ostream& out, const char* tag, const std::vector<DataArray>& data,
            std::size_t tuples, const char* of) {
  out << "<" << tag << ">\n";
  for (const auto& a : data) {
    if (a.components < 1 || a.values.size() != tuples * std::size_t(a.components))
      throw std::invalid_argument("vtk: array " + a.name + " has " +
                                  std::to_string(a.values.size()) + " values, expected " +
                                  std::to_string(a.components) + " per " + of + " for " +
                                  std::to_string(tuples));
    data_array(out, a);
  }
  out << "</" << tag << ">\n";
}

void header(std::ostream& out, const char* type) {
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
      << "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
}

int nodes_per_cell(PolyData::Cells kind) {
  return kind == PolyData::Cells::verts ? 1 : kind == PolyData::Cells::lines ? 2 : 3;
}

}  // namespace

DataArray scalars(std::string name, std::vector<double> values, bool float32) {
  return {std::move(name), 1, std::move(values), float32};
}

DataArray vectors(std::string name, std::span<const Vec3> values, bool float32) {
  DataArray a{std::move(name), 3, {}, float32};
  a.values.reserve(3 * values.size());
  for (const Vec3& v : values) a.values.insert(a.values.end(), v.data(), v.data() + 3);
  return a;
}

std::vector<std::int64_t> one_vertex_per_point(std::size_t n) {
  std::vector<std::int64_t> c(n);
  std::iota(c.begin(), c.end(), std::int64_t{0});
  return c;
}

void write(std::ostream& out, const PolyData& d) {
  const int per = nodes_per_cell(d.kind);
  if (d.connectivity.size() % per != 0)
    throw std::invalid_argument("vtk: connectivity of " + std::to_string(d.connectivity.size()) +
                                " is not a whole number of cells of " + std::to_string(per));
  const std::size_t cells = d.connectivity.size() / per;
  for (const std::int64_t i : d.connectivity)
    if (i < 0 || std::size_t(i) >= d.points.size())
      throw std::invalid_argument("vtk: a cell names point " + std::to_string(i) + " of " +
                                  std::to_string(d.points.size()));
  const char* tag = d.kind == PolyData::Cells::verts   ? "Verts"
                    : d.kind == PolyData::Cells::lines ? "Lines"
                                                       : "Polys";
  header(out, "PolyData");
  out << "<PolyData>\n<Piece NumberOfPoints=\"" << d.points.size() << "\"";
  for (const char* t : {"Verts", "Lines", "Strips", "Polys"})
    out << " NumberOf" << t << "=\"" << (std::strcmp(t, tag) == 0 ? cells : 0) << "\"";
  out << ">\n";
  arrays(out, "PointData", d.point_data, d.points.size(), "point");
  arrays(out, "CellData", d.cell_data, cells, "cell");
  out << "<Points>\n";
  data_array(out, vectors("", d.points, false));
  out << "</Points>\n<" << tag << ">\n";
  std::vector<std::int64_t> offsets(cells);
  for (std::size_t c = 0; c < cells; ++c) offsets[c] = std::int64_t(c + 1) * per;
  data_array(out, "Int64", "connectivity", 1, d.connectivity);
  data_array(out, "Int64", "offsets", 1, offsets);
  out << "</" << tag << ">\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

void write(std::ostream& out, const ImageData& d) {
  std::size_t nodes = 1;
  std::ostringstream extent;
  for (int a = 0; a < 3; ++a) {
    if (d.hi[a] < d.lo[a]) throw std::invalid_argument("vtk: an image block with hi < lo");
    nodes *= std::size_t(d.hi[a] - d.lo[a] + 1);
    extent << (a ? " " : "") << d.lo[a] << " " << d.hi[a];
  }
  header(out, "ImageData");
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << "<ImageData WholeExtent=\""
      << extent.str() << "\" Origin=\"" << d.origin[0] << " " << d.origin[1] << " " << d.origin[2]
      << "\" Spacing=\"" << d.spacing << " " << d.spacing << " " << d.spacing
      << "\">\n<Piece Extent=\"" << extent.str() << "\">\n";
  arrays(out, "PointData", d.point_data, nodes, "node");
  out << "<CellData>\n</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
}

void write(std::ostream& out, std::span<const CollectionEntry> collection) {
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  header(out, "Collection");
  out << "<Collection>\n";
  for (const auto& e : collection)
    out << "<DataSet timestep=\"" << e.time << "\" group=\"\" part=\"" << e.part << "\" name=\""
        << e.name << "\" file=\"" << e.file << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
}

}  // namespace cytosol::harness::vtk
