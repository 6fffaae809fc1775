#include "solver/membrane/membrane_diagnostics.hpp"

#include <vector>

#include "solver/mesh/measures.hpp"
#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {

MembraneDiagnostics diagnose(const MembraneReference& ref, std::span<const Vec3> x) {
  MembraneDiagnostics d;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!x[i].allFinite()) {
      d.first_non_finite_node = static_cast<int>(i);
      return d;
    }
  const AreaVolume av = area_and_volume(x, ref.triangles);
  d.area_um2 = av.area_um2;
  d.volume_um3 = av.volume_um3;
  for (std::size_t i = 0; i < ref.edges.size(); ++i) {
    const EdgeWings& e = ref.edges[i];
    const double ratio = (x[e.b] - x[e.c]).norm() / ref.r0_um[i];
    if (d.max_ratio_edge < 0 || ratio > d.max_edge_ratio) {
      d.max_edge_ratio = ratio;
      d.max_ratio_edge = static_cast<int>(i);
    }
    if (d.min_ratio_edge < 0 || ratio < d.min_edge_ratio) {
      d.min_edge_ratio = ratio;
      d.min_ratio_edge = static_cast<int>(i);
    }
  }
  std::vector<Vec3> normal;
  normal.reserve(ref.triangles.size());
  for (const Triangle& t : ref.triangles)
    normal.push_back(twice_area_normal(x[t[0]], x[t[1]], x[t[2]]));
  std::vector<int> opposed(ref.triangles.size(), 0);
  for (const EdgeWings& e : ref.edges)
    if (normal[e.t_abc].dot(normal[e.t_dcb]) < 0.0) {
      ++opposed[e.t_abc];
      ++opposed[e.t_dcb];
    }
  for (int n : opposed) d.inverted_triangles += n == 3;
  return d;
}

}  // namespace cytosol
