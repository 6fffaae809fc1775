#include "solver/mesh/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {
namespace {

struct Face {
  Triangle v;
  Vec3 normal;  // unit, outward
  bool alive = true;
};

int farthest(std::span<const Vec3> p, auto&& distance) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(p.size()); ++i)
    if (distance(p[i]) > distance(p[best])) best = i;
  return best;
}

// Four points spanning a tetrahedron of maximal extent, greedily.
std::array<int, 4> initial_tetrahedron(std::span<const Vec3> p, double eps) {
  const int i0 = 0;
  const int i1 = farthest(p, [&](const Vec3& q) { return (q - p[i0]).norm(); });
  const Vec3 axis = (p[i1] - p[i0]).normalized();
  const int i2 = farthest(p, [&](const Vec3& q) { return (q - p[i0]).cross(axis).norm(); });
  const Vec3 n = twice_area_normal(p[i0], p[i1], p[i2]).normalized();
  const int i3 = farthest(p, [&](const Vec3& q) { return std::abs((q - p[i0]).dot(n)); });
  if (!n.allFinite() || std::abs((p[i3] - p[i0]).dot(n)) <= eps)
    throw std::invalid_argument("convex_hull: the points are coplanar");
  return {i0, i1, i2, i3};
}

}  // namespace

std::vector<Triangle> convex_hull(std::span<const Vec3> p) {
  if (p.size() < 4) throw std::invalid_argument("convex_hull: needs at least 4 points");
  double scale = 0.0;
  for (const Vec3& q : p) scale = std::max(scale, (q - p[0]).norm());
  const double eps = 1e-12 * scale;
  const auto tet = initial_tetrahedron(p, eps);
  const Vec3 inside = 0.25 * (p[tet[0]] + p[tet[1]] + p[tet[2]] + p[tet[3]]);

  std::vector<Face> faces;
  auto add_face = [&](int a, int b, int c) {
    Vec3 n = twice_area_normal(p[a], p[b], p[c]).normalized();
    if (n.dot(p[a] - inside) < 0.0) {
      std::swap(b, c);
      n = -n;
    }
    faces.push_back({{a, b, c}, n});
  };
  add_face(tet[0], tet[1], tet[2]);
  add_face(tet[0], tet[1], tet[3]);
  add_face(tet[0], tet[2], tet[3]);
  add_face(tet[1], tet[2], tet[3]);

  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    if (std::find(tet.begin(), tet.end(), i) != tet.end()) continue;
    // Faces that see the new point go; the boundary of that region (directed
    // edges whose reverse is not removed) is joined to the point.
    std::set<std::pair<int, int>> removed_edges;
    for (Face& f : faces)
      if (f.alive && f.normal.dot(p[i] - p[f.v[0]]) > eps) {
        f.alive = false;
        for (int k = 0; k < 3; ++k) removed_edges.emplace(f.v[k], f.v[(k + 1) % 3]);
      }
    for (const auto& [u, v] : removed_edges)
      if (!removed_edges.contains({v, u}))
        faces.push_back({{u, v, i}, twice_area_normal(p[u], p[v], p[i]).normalized()});
    if (faces.size() > 8 * p.size()) std::erase_if(faces, [](const Face& f) { return !f.alive; });
  }
  std::vector<Triangle> out;
  for (const Face& f : faces)
    if (f.alive) out.push_back(f.v);
  return out;
}

}  // namespace cytosol
