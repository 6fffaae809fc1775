#include "solver/mesh/edges.hpp"

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace cytosol {
namespace {

struct DirectedEdge {
  std::int64_t key;  // (from, to) packed, sorts by from then to
  int wing;
  int triangle;
};

std::int64_t pack(int from, int to) {
  return (static_cast<std::int64_t>(from) << 32) | static_cast<std::uint32_t>(to);
}

std::vector<DirectedEdge> directed_edges(std::span<const Triangle> triangles) {
  std::vector<DirectedEdge> out;
  out.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Triangle& tri = triangles[t];
      out.push_back({pack(tri[k], tri[(k + 1) % 3]), tri[(k + 2) % 3], static_cast<int>(t)});
    }
  std::sort(out.begin(), out.end(), [](auto& l, auto& r) { return l.key < r.key; });
  return out;
}

[[noreturn]] void throw_edge(const char* what, int from, int to) {
  std::ostringstream msg;
  msg << "mesh edge " << from << "-" << to << " " << what
      << " (needs a closed, consistently oriented surface)";
  throw std::invalid_argument(msg.str());
}

}  // namespace

std::vector<std::array<int, 2>> unique_edges(std::span<const Triangle> triangles) {
  std::vector<std::array<int, 2>> out;
  out.reserve(3 * triangles.size());
  for (const Triangle& tri : triangles)
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k], v = tri[(k + 1) % 3];
      out.push_back({std::min(u, v), std::max(u, v)});
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<EdgeWings> edge_wings(std::span<const Triangle> triangles) {
  const std::vector<DirectedEdge> directed = directed_edges(triangles);
  auto find = [&](int from, int to) {
    const std::int64_t key = pack(from, to);
    auto it = std::lower_bound(directed.begin(), directed.end(), key,
                               [](const DirectedEdge& e, std::int64_t k) { return e.key < k; });
    return it != directed.end() && it->key == key ? &*it : nullptr;
  };
  std::vector<EdgeWings> out;
  for (std::size_t i = 0; i < directed.size(); ++i) {
    const int from = static_cast<int>(directed[i].key >> 32);
    const int to = static_cast<int>(directed[i].key & 0xffffffff);
    if (i + 1 < directed.size() && directed[i + 1].key == directed[i].key)
      throw_edge("is traversed twice in the same direction", from, to);
    const DirectedEdge* reverse = find(to, from);
    if (reverse == nullptr) throw_edge("has only one triangle", from, to);
    if (from < to)
      out.push_back(
          {from, to, directed[i].wing, reverse->wing, directed[i].triangle, reverse->triangle});
  }
  return out;
}

}  // namespace cytosol
