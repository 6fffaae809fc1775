#pragma once
// The OIF terms that live on the edges, in one pass: stretching (stretching.hpp), bending
// (bending.hpp) and membrane viscosity (viscosity.hpp). Each edge's nodes are read and its
// forces written once for all three, and bending takes the wings' normals from the cell's
// geometry (cell_geometry.hpp) instead of two cross products per edge.
#include <span>

#include "solver/membrane/cell_geometry.hpp"
#include "solver/membrane/membrane_params.hpp"
#include "solver/membrane/membrane_reference.hpp"

namespace cytosol {

// Adds the forces (nN) of the terms with a non-zero coefficient to f for the cell at x (um)
// moving with v (um/us; read only when k_visc != 0); g is read only when k_b != 0.
void add_edge_forces(const MembraneReference& ref, const MembraneParams& p, const CellGeometry& g,
                     std::span<const Vec3> x, std::span<const Vec3> v, std::span<Vec3> f);

}  // namespace cytosol
