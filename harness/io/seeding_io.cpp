#include "harness/io/seeding_io.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "harness/io/atomic_file.hpp"

namespace cytosol::harness {
namespace {

constexpr std::string_view kMagic = "# cytosol-seeding v2";
constexpr std::array<std::string_view, 7> kKeys = {"r_h_um", "phi",       "box_um", "periodic",
                                                   "seed",   "c_star_um", "n"};

std::string exact(double v) {
  std::array<char, 32> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), v).ptr;
  return std::string(buf.data(), end);
}

// Errors name the file and the line.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    std::ostringstream msg;
    msg << path_ << ":" << line << ": " << what;
    throw SeedingFileError(msg.str());
  }

  template <class T>
  T number(std::string_view text, std::size_t line, std::string_view what) const {
    T v{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
      fail(line,
           "expected a number for " + std::string(what) + ", got '" + std::string(text) + "'");
    return v;
  }

  // Three comma-separated numbers.
  template <class T>
  std::array<T, 3> triple(std::string_view text, std::size_t line, std::string_view key) const {
    std::array<T, 3> out{};
    for (int k = 0; k < 3; ++k) {
      const auto comma = text.find(',');
      if ((comma == std::string_view::npos) != (k == 2))
        fail(line, std::string(key) + " needs three comma-separated values");
      out[k] = number<T>(text.substr(0, comma), line, key);
      text.remove_prefix(k == 2 ? text.size() : comma + 1);
    }
    return out;
  }

 private:
  std::string path_;
};

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  while (!s.empty()) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string_view::npos) break;
    s.remove_prefix(b);
    const auto e = s.find_first_of(" \t\r");
    out.push_back(s.substr(0, e));
    s.remove_prefix(e == std::string_view::npos ? s.size() : e);
  }
  return out;
}

}  // namespace

void write_seeding(const std::string& path, const particles::Seeding& s) {
  write_atomically(path, [&](std::ostream& out) {
    const Vec3& L = s.box.length_um;
    const auto& p = s.box.periodic;
    out << kMagic << " r_h_um=" << exact(s.r_h_um) << " phi=" << exact(s.phi)
        << " box_um=" << exact(L[0]) << ',' << exact(L[1]) << ',' << exact(L[2])
        << " periodic=" << p[0] << ',' << p[1] << ',' << p[2] << " seed=" << s.seed
        << " c_star_um=" << exact(s.c_star_um) << " n=" << s.x.size() << '\n';
    for (const Vec3& x : s.x)
      out << exact(x[0]) << ' ' << exact(x[1]) << ' ' << exact(x[2]) << '\n';
  });
}

particles::Seeding read_seeding(const std::string& path) {
  const Reader r(path);
  std::ifstream in(path);
  if (!in) throw SeedingFileError(path + ": cannot open for reading");
  std::string text;
  const bool read = static_cast<bool>(std::getline(in, text));
  if (read && std::string_view(text).starts_with("# cytosol-seeding v1"))
    r.fail(1, "a v1 seeding file, which does not record c_star_um: delete it and the case reseeds");
  if (!read || !std::string_view(text).starts_with(kMagic))
    r.fail(1, "not a seeding file: the first line must begin with '" + std::string(kMagic) + "'");

  std::map<std::string_view, std::string_view> header;
  const std::string_view head = std::string_view(text).substr(kMagic.size());
  for (std::string_view w : words(head)) {
    const auto eq = w.find('=');
    const std::string_view key = w.substr(0, eq);
    if (eq == std::string_view::npos || std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      r.fail(1, "unexpected header entry '" + std::string(w) + "'");
    if (!header.emplace(key, w.substr(eq + 1)).second)
      r.fail(1, "repeated key " + std::string(key));
  }
  for (std::string_view key : kKeys)
    if (!header.contains(key)) r.fail(1, "missing header key " + std::string(key));

  particles::Seeding s;
  s.r_h_um = r.number<double>(header["r_h_um"], 1, "r_h_um");
  s.phi = r.number<double>(header["phi"], 1, "phi");
  const auto L = r.triple<double>(header["box_um"], 1, "box_um");
  const auto periodic = r.triple<int>(header["periodic"], 1, "periodic");
  s.seed = r.number<std::uint64_t>(header["seed"], 1, "seed");
  s.c_star_um = r.number<double>(header["c_star_um"], 1, "c_star_um");
  const auto n = r.number<std::size_t>(header["n"], 1, "n");
  if (!(s.r_h_um > 0.0)) r.fail(1, "r_h_um must be > 0");
  if (!(s.phi >= 0.0 && s.phi < 1.0)) r.fail(1, "phi must be in [0, 1)");
  if (!(s.c_star_um >= 0.0)) r.fail(1, "c_star_um must be >= 0");
  for (int k = 0; k < 3; ++k) {
    if (!(L[k] > 0.0)) r.fail(1, "box_um must be > 0 on every axis");
    if (periodic[k] != 0 && periodic[k] != 1) r.fail(1, "periodic takes 0 or 1 per axis");
    s.box.length_um[k] = L[k];
    s.box.periodic[k] = periodic[k] == 1;
  }

  constexpr std::array<std::string_view, 3> kAxis = {"x", "y", "z"};
  // The header's n is untrusted: reserve no more than the file could hold ("0 0 0\n" per point).
  s.x.reserve(std::min<std::uintmax_t>(n, std::filesystem::file_size(path) / 6));
  std::size_t line = 1;
  while (std::getline(in, text)) {
    ++line;
    const auto w = words(text);
    if (w.empty()) continue;  // blank lines (a trailing one) carry nothing
    if (s.x.size() == n) r.fail(line, "more positions than the header's n = " + std::to_string(n));
    if (w.size() != 3) r.fail(line, "expected three numbers 'x y z', got '" + text + "'");
    Vec3 x;
    for (int k = 0; k < 3; ++k) {
      x[k] = r.number<double>(w[k], line, kAxis[k]);
      if (!std::isfinite(x[k])) r.fail(line, std::string(kAxis[k]) + " is not finite");
      if (!s.box.periodic[k] && (x[k] < 0.0 || x[k] > L[k]))
        r.fail(line, std::string(kAxis[k]) + " = " + exact(x[k]) +
                         " lies outside the bounded box [0, " + exact(L[k]) + "]");
    }
    s.x.push_back(x);
  }
  if (s.x.size() != n)
    r.fail(line, "found " + std::to_string(s.x.size()) +
                     " positions, the header says n = " + std::to_string(n));
  return s;
}

}  // namespace cytosol::harness
