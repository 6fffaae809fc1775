#include "solver/membrane/cell_points.hpp"

#include <utility>

#include "solver/mesh/measures.hpp"

namespace cytosol {

PointSet make_cell_points(const Mesh& mesh, std::span<const Vec3> centres_um, std::string name,
                          double mass_pg) {
  PointSet set;
  set.name = std::move(name);
  set.mass_pg = mass_pg;
  const Vec3 centroid = node_centroid(mesh.nodes);
  for (const Vec3& c : centres_um)
    for (const Vec3& x : mesh.nodes) set.x.push_back(x - centroid + c);
  set.v.assign(set.x.size(), Vec3::Zero());
  set.f.assign(set.x.size(), Vec3::Zero());
  return set;
}

}  // namespace cytosol
