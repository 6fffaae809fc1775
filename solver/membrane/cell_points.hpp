#pragma once
// Placing cells: one PointSet holding several copies of a mesh, cell c on nodes
// [c n, (c + 1) n), n = mesh.nodes.size(), the layout MembraneEffect expects.
#include <span>
#include <string>

#include "solver/core/points.hpp"
#include "solver/mesh/mesh.hpp"

namespace cytosol {

// Each copy is translated so that its node centroid sits at its centre (um);
// velocities and forces zero.
PointSet make_cell_points(const Mesh& mesh, std::span<const Vec3> centres_um, std::string name,
                          double mass_pg = 1.0);

}  // namespace cytosol
