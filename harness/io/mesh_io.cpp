#include "harness/io/mesh_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "harness/io/atomic_file.hpp"

namespace cytosol::harness {
namespace {

namespace fs = std::filesystem;

// Significant lines of a text file (blank lines and '#' comments skipped), split
// on whitespace, with the line number for messages.
class LineReader {
 public:
  explicit LineReader(const fs::path& file) : file_(file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw MeshFileError(file.string() + ": cannot open: " + std::strerror(errno));
    std::ostringstream all;
    all << in.rdbuf();
    text_ = all.str();
  }

  // False at the end of the file.
  bool next(std::vector<std::string_view>& tokens) {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      std::string_view line(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      line = line.substr(0, line.find('#'));
      tokens.clear();
      for (std::size_t i = 0; i < line.size();) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        std::size_t j = i;
        while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
        if (j > i) tokens.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!tokens.empty()) return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw MeshFileError(file_.string() + ":" + std::to_string(line_) + ": " + what);
  }
  [[noreturn]] void fail_at_end(const std::string& what) const {
    throw MeshFileError(file_.string() + ": " + what);
  }

  double number(std::string_view token) const {
    token = without_plus(token);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value))
      fail("expected a finite number, found '" + std::string(token) + "'");
    return value;
  }

  long long integer(std::string_view token, long long lo, long long hi, const char* what) const {
    token = without_plus(token);
    long long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size())
      fail(std::string("expected an integer ") + what + ", found '" + std::string(token) + "'");
    if (value < lo || value > hi)
      fail(std::string(what) + " " + std::to_string(value) + " outside [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "]");
    return value;
  }

  std::size_t size_bytes() const { return text_.size(); }

 private:
  // from_chars reads no leading '+', which other writers emit.
  static std::string_view without_plus(std::string_view token) {
    return token.size() > 1 && token[0] == '+' ? token.substr(1) : token;
  }

  fs::path file_;
  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

constexpr long long kMaxCount = 100'000'000;

void require_tokens(const LineReader& in, const std::vector<std::string_view>& t, std::size_t n,
                    const char* what) {
  if (t.size() != n)
    in.fail("expected " + std::to_string(n) + " " + what + ", found " + std::to_string(t.size()) +
            " values");
}

Vec3 parse_node(const LineReader& in, const std::vector<std::string_view>& t, std::size_t first) {
  return {in.number(t[first]), in.number(t[first + 1]), in.number(t[first + 2])};
}

Triangle parse_triangle(const LineReader& in, const std::vector<std::string_view>& t,
                        std::size_t first, std::size_t nodes) {
  const long long hi = static_cast<long long>(nodes) - 1;
  Triangle tri;
  for (int k = 0; k < 3; ++k)
    tri[k] = static_cast<int>(in.integer(t[first + k], 0, hi, "node index"));
  if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) in.fail("triangle repeats a node");
  return tri;
}

// Shortest text that reads back to the same double.
void put(std::string& out, double value) {
  std::array<char, 32> buf;
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  out.append(buf.data(), end);
}

std::string node_lines(const Mesh& m) {
  std::string out;
  for (const Vec3& x : m.nodes) {
    for (int k = 0; k < 3; ++k) {
      put(out, x[k]);
      out += k < 2 ? ' ' : '\n';
    }
  }
  return out;
}

std::string triangle_lines(const Mesh& m, const char* prefix) {
  std::string out;
  for (const Triangle& t : m.triangles)
    out += prefix + std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) +
           '\n';
  return out;
}

// The harness's whole-or-nothing writer, its errors as MeshFileError.
void write_whole(const fs::path& file, const std::string& content) {
  try {
    write_atomically(file.string(), [&](std::ostream& out) { out << content; });
  } catch (const std::exception& e) {
    throw MeshFileError(file.string() + ": cannot write: " + e.what());
  }
}

std::string lower_extension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

Mesh read_off(const fs::path& file) {
  LineReader in(file);
  std::vector<std::string_view> t;
  if (!in.next(t)) in.fail_at_end("empty, expected the OFF header");
  if (t[0] != "OFF") in.fail("expected the OFF header, found '" + std::string(t[0]) + "'");
  t.erase(t.begin());  // counts may follow on the header line
  if (t.empty() && !in.next(t)) in.fail_at_end("ends before the counts line");
  if (t.size() != 2 && t.size() != 3) in.fail("expected counts 'nodes faces [edges]'");
  const auto nodes = static_cast<std::size_t>(in.integer(t[0], 1, kMaxCount, "node count"));
  const auto faces = static_cast<std::size_t>(in.integer(t[1], 1, kMaxCount, "face count"));
  Mesh m;
  // Counts are untrusted: reserve no more than the file could hold.
  m.nodes.reserve(std::min(nodes, in.size_bytes() / 6));
  m.triangles.reserve(std::min(faces, in.size_bytes() / 8));
  while (m.nodes.size() < nodes) {
    if (!in.next(t))
      in.fail_at_end("ends after " + std::to_string(m.nodes.size()) + " of " +
                     std::to_string(nodes) + " nodes");
    require_tokens(in, t, 3, "coordinates");
    m.nodes.push_back(parse_node(in, t, 0));
  }
  while (m.triangles.size() < faces) {
    if (!in.next(t))
      in.fail_at_end("ends after " + std::to_string(m.triangles.size()) + " of " +
                     std::to_string(faces) + " faces");
    if (in.integer(t[0], 1, kMaxCount, "face size") != 3)
      in.fail("only triangles are supported, face has " + std::string(t[0]) + " nodes");
    if (t.size() < 4) in.fail("expected 3 node indices after the face size");
    for (std::size_t k = 4; k < t.size(); ++k) in.number(t[k]);  // optional face colour
    m.triangles.push_back(parse_triangle(in, t, 1, nodes));
  }
  if (in.next(t)) in.fail("unexpected content after the last face");
  return m;
}

void write_off(const fs::path& file, const Mesh& mesh) {
  write_whole(file, "OFF\n" + std::to_string(mesh.nodes.size()) + ' ' +
                        std::to_string(mesh.triangles.size()) + " 0\n" + node_lines(mesh) +
                        triangle_lines(mesh, "3 "));
}

PyOifFiles pyoif_files(const fs::path& prefix) {
  fs::path nodes = prefix, triangles = prefix;
  nodes += "nodes.dat";
  triangles += "triangles.dat";
  return {nodes, triangles};
}

Mesh read_pyoif(const PyOifFiles& files) {
  Mesh m;
  std::vector<std::string_view> t;
  LineReader nodes(files.nodes);
  while (nodes.next(t)) {
    require_tokens(nodes, t, 3, "coordinates");
    m.nodes.push_back(parse_node(nodes, t, 0));
  }
  if (m.nodes.empty()) nodes.fail_at_end("has no nodes");
  LineReader triangles(files.triangles);
  while (triangles.next(t)) {
    require_tokens(triangles, t, 3, "node indices");
    m.triangles.push_back(parse_triangle(triangles, t, 0, m.nodes.size()));
  }
  if (m.triangles.empty()) triangles.fail_at_end("has no triangles");
  return m;
}

void write_pyoif(const PyOifFiles& files, const Mesh& mesh) {
  write_whole(files.nodes, node_lines(mesh));
  write_whole(files.triangles, triangle_lines(mesh, ""));
}

void write_vtk(const fs::path& file, const Mesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  write_whole(file, "# vtk DataFile Version 3.0\ncytosol mesh\nASCII\nDATASET POLYDATA\nPOINTS " +
                        std::to_string(mesh.nodes.size()) + " double\n" + node_lines(mesh) +
                        "POLYGONS " + std::to_string(n) + ' ' + std::to_string(4 * n) + '\n' +
                        triangle_lines(mesh, "3 "));
}

Mesh read_mesh(const fs::path& file) {
  const std::string ext = lower_extension(file);
  if (ext == ".off") return read_off(file);
  if (ext == ".vtk") throw MeshFileError(file.string() + ": VTK is written, not read; use OFF");
  return read_pyoif(pyoif_files(file));
}

std::vector<fs::path> write_mesh(const fs::path& file, const Mesh& mesh) {
  const std::string ext = lower_extension(file);
  if (ext == ".off" || ext == ".vtk") {
    (ext == ".off" ? write_off : write_vtk)(file, mesh);
    return {file};
  }
  const PyOifFiles pair = pyoif_files(file);
  write_pyoif(pair, mesh);
  return {pair.nodes, pair.triangles};
}

}  // namespace cytosol::harness
