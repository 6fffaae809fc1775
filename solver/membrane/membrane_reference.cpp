#include "solver/membrane/membrane_reference.hpp"

#include <stdexcept>

#include "solver/mesh/dihedral_angle.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/mesh/mesh_check.hpp"

namespace cytosol {

MembraneReference relaxed_reference(const Mesh& relaxed) {
  const MeshReport report = check_mesh(relaxed);
  if (!report.closed_surface())
    throw std::invalid_argument("membrane mesh is not a closed outward surface: " + report.problem);
  MembraneReference ref;
  ref.x0_um = relaxed.nodes;
  ref.triangles = relaxed.triangles;
  ref.edges = edge_wings(relaxed.triangles);
  const auto& x = ref.x0_um;
  for (const EdgeWings& e : ref.edges) {
    ref.r0_um.push_back((x[e.b] - x[e.c]).norm());
    ref.theta0.push_back(dihedral_angle(x[e.a], x[e.b], x[e.c], x[e.d]));
  }
  ref.A0_um2 = triangle_areas(x, ref.triangles);
  const AreaVolume av = area_and_volume(relaxed);
  ref.S0_um2 = av.area_um2;
  ref.V0_um3 = av.volume_um3;
  return ref;
}

}  // namespace cytosol
