#include "solver/mesh/icosphere.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "solver/mesh/convex_hull.hpp"

namespace cytosol {
namespace {

Mesh icosahedron() {
  const double g = std::numbers::phi;
  Mesh m;
  for (double s : {-1.0, 1.0})
    for (double t : {-1.0, 1.0}) {
      m.nodes.emplace_back(s, t * g, 0.0);
      m.nodes.emplace_back(0.0, s, t * g);
      m.nodes.emplace_back(t * g, 0.0, s);
    }
  for (Vec3& x : m.nodes) x.normalize();
  m.triangles = convex_hull(m.nodes);
  return m;
}

// Node indices of the points of one refined face, (i, j) meaning
// v0 + (i (v1 - v0) + j (v2 - v0)) / f; nodes on the face's edges are shared
// with the neighbour across the edge.
class FaceGrid {
 public:
  FaceGrid(Mesh& m, std::map<std::pair<int, int>, int>& edge_first, const Triangle& face, int f)
      : m_(m), edge_first_(edge_first), v_(face), f_(f) {}

  int node(int i, int j) {
    if (i == 0 && j == 0) return v_[0];
    if (i == f_ && j == 0) return v_[1];
    if (i == 0 && j == f_) return v_[2];
    if (j == 0) return edge_node(v_[0], v_[1], i);
    if (i == 0) return edge_node(v_[0], v_[2], j);
    if (i + j == f_) return edge_node(v_[1], v_[2], j);
    return add(i, j);
  }

 private:
  // The k-th of the f - 1 inner nodes from `from` towards `to`.
  int edge_node(int from, int to, int k) {
    const auto key = std::minmax(from, to);
    auto [it, fresh] = edge_first_.try_emplace({key.first, key.second}, 0);
    if (fresh) {
      it->second = static_cast<int>(m_.nodes.size());
      for (int s = 1; s < f_; ++s)
        m_.nodes.push_back(m_.nodes[key.first] +
                           s * (m_.nodes[key.second] - m_.nodes[key.first]) / f_);
    }
    return it->second + (from == key.first ? k : f_ - k) - 1;
  }
  int add(int i, int j) {
    const Vec3& o = m_.nodes[v_[0]];
    m_.nodes.push_back(o + (i * (m_.nodes[v_[1]] - o) + j * (m_.nodes[v_[2]] - o)) / f_);
    return static_cast<int>(m_.nodes.size()) - 1;
  }
  Mesh& m_;
  std::map<std::pair<int, int>, int>& edge_first_;
  Triangle v_;
  int f_;
};

}  // namespace

Mesh make_icosphere(int frequency) {
  if (frequency < 1)
    throw std::invalid_argument("icosphere frequency must be >= 1, got " +
                                std::to_string(frequency));
  const Mesh base = icosahedron();
  Mesh m;
  m.nodes = base.nodes;
  std::map<std::pair<int, int>, int> edge_first;
  const int f = frequency;
  for (const Triangle& face : base.triangles) {
    FaceGrid grid(m, edge_first, face, f);
    // Rows of the face's barycentric grid; index (i, j) -> node, cached per row.
    std::vector<std::vector<int>> id(f + 1);
    for (int i = 0; i <= f; ++i)
      for (int j = 0; i + j <= f; ++j) id[i].push_back(grid.node(i, j));
    for (int i = 0; i < f; ++i)
      for (int j = 0; i + j < f; ++j) {
        m.triangles.push_back({id[i][j], id[i + 1][j], id[i][j + 1]});
        if (i + j + 1 < f) m.triangles.push_back({id[i + 1][j], id[i + 1][j + 1], id[i][j + 1]});
      }
  }
  for (Vec3& x : m.nodes) x.normalize();
  return m;
}

Mesh make_fibonacci_sphere(int nodes) {
  if (nodes < 12)
    throw std::invalid_argument("sphere needs at least 12 nodes, got " + std::to_string(nodes));
  Mesh m;
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < nodes; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / nodes;
    const double r = std::sqrt(1.0 - z * z);
    m.nodes.emplace_back(r * std::cos(golden_angle * i), r * std::sin(golden_angle * i), z);
  }
  m.triangles = convex_hull(m.nodes);
  return m;
}

Mesh make_unit_sphere(int nodes) {
  if (nodes >= 12) {
    const int f = static_cast<int>(std::lround(std::sqrt((nodes - 2) / 10.0)));
    if (10 * f * f + 2 == nodes) return make_icosphere(f);
  }
  return make_fibonacci_sphere(nodes);
}

}  // namespace cytosol
