#pragma once
// The room the DPs have inside a cell: the volume where a DP centre is inside the membrane
// and farther than c* from every node, so that it feels no inner repulsion
// (node_repulsion.hpp). A relaxed seeding packs its DPs into this volume, not into the
// cell's; the jamming onset of Table 3's RBC column follows phi V_cell / V_accessible.
#include <span>

#include "solver/mesh/mesh.hpp"

namespace cytosol::confinement {

// Counted at the centres of a cubic grid of spacing_um over the nodes' box (the count is the
// same on any thread count). Throws std::invalid_argument for spacing_um <= 0 or
// c_star_um < 0.
double accessible_volume_um3(std::span<const Vec3> nodes, std::span<const Triangle> triangles,
                             double c_star_um, double spacing_um);

// The grid for DPs of radius r_h: 0.1 r_h. The 1002-node RBC's fraction at c* 2 r_h reads
// 0.5313 on it and on a grid of 0.05 r_h.
inline double accessible_grid_um(double r_h_um) { return 0.1 * r_h_um; }

}  // namespace cytosol::confinement
