#include "solver/mesh/mesh_check.hpp"

#include <algorithm>
#include <sstream>
#include <utility>
#include <vector>

#include "solver/mesh/measures.hpp"

namespace cytosol {
namespace {

template <class... Args>
std::string describe(const Args&... parts) {
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

std::string index_problem(const Mesh& m) {
  const int n = static_cast<int>(m.nodes.size());
  std::vector<bool> used(m.nodes.size(), false);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& tri = m.triangles[t];
    for (int i : tri) {
      if (i < 0 || i >= n)
        return describe("triangle ", t, " has node index ", i, " outside [0, ", n, ")");
      used[i] = true;
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
      return describe("triangle ", t, " repeats a node");
  }
  for (int i = 0; i < n; ++i)
    if (!used[i]) return describe("node ", i, " is in no triangle");
  return {};
}

struct EdgeUse {
  int lo, hi;
  bool forward;  // the triangle runs lo -> hi
};

// Fills closed / manifold (edges) / oriented; returns the first problem.
std::string edge_problem(const Mesh& m, MeshReport& r) {
  std::vector<EdgeUse> uses;
  for (const Triangle& tri : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k], v = tri[(k + 1) % 3];
      uses.push_back({std::min(u, v), std::max(u, v), u < v});
    }
  std::sort(uses.begin(), uses.end(),
            [](auto& a, auto& b) { return std::pair(a.lo, a.hi) < std::pair(b.lo, b.hi); });
  r.closed = r.manifold = r.oriented = true;
  std::string problem;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const std::size_t count = j - i;
    ++r.edges;
    std::string here;
    if (count == 1) {
      r.closed = false;
      here = "has one triangle (open surface)";
    } else if (count > 2) {
      r.manifold = false;
      here = describe("has ", count, " triangles (non-manifold)");
    } else if (uses[i].forward == uses[i + 1].forward) {
      r.oriented = false;
      here = "is run in the same direction by both triangles (inconsistent orientation)";
    }
    if (problem.empty() && !here.empty())
      problem = describe("edge ", uses[i].lo, "-", uses[i].hi, " ", here);
    i = j;
  }
  return problem;
}

// On a closed oriented edge-manifold surface the triangles around each node
// must form one fan: their opposite edges chain into a single cycle.
std::string fan_problem(const Mesh& m) {
  std::vector<std::vector<std::pair<int, int>>> link(m.nodes.size());
  for (const Triangle& tri : m.triangles)
    for (int k = 0; k < 3; ++k) link[tri[k]].emplace_back(tri[(k + 1) % 3], tri[(k + 2) % 3]);
  for (std::size_t i = 0; i < link.size(); ++i) {
    const auto& fan = link[i];
    std::size_t steps = 0;
    int at = fan.front().first;
    do {
      auto next = std::find_if(fan.begin(), fan.end(), [&](auto& p) { return p.first == at; });
      if (next == fan.end()) break;
      at = next->second;
      ++steps;
    } while (at != fan.front().first && steps <= fan.size());
    if (steps != fan.size())
      return describe("node ", i, " joins ", fan.size(), " triangles in more than one fan");
  }
  return {};
}

}  // namespace

MeshReport check_mesh(const Mesh& mesh) {
  MeshReport r;
  r.nodes = static_cast<int>(mesh.nodes.size());
  r.triangles = static_cast<int>(mesh.triangles.size());
  if (mesh.triangles.empty()) {
    r.problem = "mesh has no triangles";
    return r;
  }
  r.problem = index_problem(mesh);
  r.indices_valid = r.problem.empty();
  if (!r.indices_valid) return r;
  r.problem = edge_problem(mesh, r);
  r.euler_characteristic = r.nodes - r.edges + r.triangles;
  if (r.closed && r.manifold && r.oriented) {
    std::string fan = fan_problem(mesh);
    r.manifold = fan.empty();
    if (r.problem.empty()) r.problem = fan;
  }
  r.outward = area_and_volume(mesh).volume_um3 > 0.0;
  if (r.problem.empty() && r.euler_characteristic != 2)
    r.problem = describe("Euler characteristic ", r.euler_characteristic, " (sphere: 2)");
  if (r.problem.empty() && !r.outward) r.problem = "normals point inward (enclosed volume <= 0)";
  return r;
}

}  // namespace cytosol
