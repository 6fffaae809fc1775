#include "harness/mesh_command.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string_view>

#include "harness/io/mesh_io.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol::harness {
namespace {

constexpr std::string_view kUsage =
    "usage: cytosol mesh sphere|rbc [--nodes N] [--radius R_um] --out FILE\n"
    "  sphere  --nodes 304, --radius 3 (um) by default; 10 f^2 + 2 nodes give an icosphere,\n"
    "          any other count a Fibonacci sphere\n"
    "  rbc     Evans-Fung biconcave cell, --nodes 1002, --radius 3.91 (um, half the\n"
    "          diameter) by default; short axis z\n"
    "  FILE    .off, .vtk (ParaView), or a PyOIF prefix P: Pnodes.dat, Ptriangles.dat\n";

struct Options {
  std::string shape;
  std::optional<int> nodes;
  std::optional<double> radius_um;
  std::string out;
};

template <class T>
std::optional<T> parse(const std::string& text) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// Throws std::invalid_argument with the reason.
Options parse_options(const std::vector<std::string>& args) {
  if (args.empty()) throw std::invalid_argument("missing shape (sphere or rbc)");
  Options o;
  o.shape = args[0];
  if (o.shape != "sphere" && o.shape != "rbc")
    throw std::invalid_argument("unknown shape '" + o.shape + "' (sphere or rbc)");
  for (std::size_t i = 1; i < args.size(); i += 2) {
    const std::string& key = args[i];
    if (i + 1 >= args.size()) throw std::invalid_argument(key + " needs a value");
    const std::string& value = args[i + 1];
    if (key == "--nodes") {
      o.nodes = parse<int>(value);
      if (!o.nodes) throw std::invalid_argument("--nodes expects an integer, got '" + value + "'");
    } else if (key == "--radius") {
      o.radius_um = parse<double>(value);
      if (!o.radius_um || !std::isfinite(*o.radius_um) || *o.radius_um <= 0.0)
        throw std::invalid_argument("--radius expects a length > 0 in um, got '" + value + "'");
    } else if (key == "--out") {
      o.out = value;
    } else {
      throw std::invalid_argument("unknown option '" + key + "'");
    }
  }
  if (o.out.empty()) throw std::invalid_argument("--out FILE is required");
  return o;
}

Mesh generate(const Options& o) {
  if (o.shape == "sphere") return make_sphere(o.radius_um.value_or(3.0), o.nodes.value_or(304));
  return make_rbc(o.nodes.value_or(1002), 2.0 * o.radius_um.value_or(3.91));
}

}  // namespace

int mesh_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    out << kUsage;
    return 0;
  }
  Mesh mesh;
  Options options;
  try {
    options = parse_options(args);
    mesh = generate(options);
  } catch (const std::invalid_argument& e) {
    err << "cytosol mesh: " << e.what() << '\n' << kUsage;
    return 2;
  }
  std::vector<std::filesystem::path> written;
  try {
    written = write_mesh(options.out, mesh);
  } catch (const MeshFileError& e) {
    err << "cytosol mesh: " << e.what() << '\n';
    return 1;
  }
  const AreaVolume av = area_and_volume(mesh);
  out << "nodes " << mesh.nodes.size() << "\ntriangles " << mesh.triangles.size()
      << "\nmean_edge_um " << mean_edge_length(mesh) << "\narea_um2 " << av.area_um2
      << "\nvolume_um3 " << av.volume_um3 << '\n';
  for (const auto& file : written) out << "written " << file.string() << '\n';
  return 0;
}

}  // namespace cytosol::harness
