#include "solver/mesh/measures.hpp"

#include "solver/mesh/edges.hpp"
#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {

AreaVolume area_and_volume(std::span<const Vec3> x, std::span<const Triangle> triangles) {
  return area_and_volume(x, triangles, [](std::size_t, const Vec3&, double) {});
}

std::vector<double> triangle_areas(std::span<const Vec3> x, std::span<const Triangle> triangles) {
  std::vector<double> out;
  out.reserve(triangles.size());
  for (const Triangle& t : triangles) out.push_back(triangle_area(x[t[0]], x[t[1]], x[t[2]]));
  return out;
}

double mean_edge_length(const Mesh& m) {
  const auto edges = unique_edges(m.triangles);
  if (edges.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& [u, v] : edges) sum += (m.nodes[u] - m.nodes[v]).norm();
  return sum / static_cast<double>(edges.size());
}

Vec3 node_centroid(std::span<const Vec3> x) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : x) sum += p;
  return x.empty() ? sum : Vec3(sum / static_cast<double>(x.size()));
}

}  // namespace cytosol
