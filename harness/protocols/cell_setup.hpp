#pragma once
// A membrane cell as a scene part, shared by the protocols with cells: the OIF
// moduli (Table A2), node mass, IB-DC friction, and the mesh (the sphere of
// Section 5.2.2 or the RBC of Section 6).
#include <cstddef>
#include <vector>

#include "harness/protocol.hpp"
#include "solver/membrane/membrane_params.hpp"
#include "solver/mesh/mesh.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {

// k_s, k_b, k_al, k_ag, k_v (defaults: `table_a2`, named `column` in the docs),
// k_visc, node mass and the coupling rule.
std::vector<KeySpec> membrane_parameters(const MembraneParams& table_a2, const std::string& column);
// sphere_radius_um, sphere_nodes, mesh_file (read in place of the generator where given)
std::vector<KeySpec> sphere_parameters();
Mesh sphere_mesh(const Params& p);
// rbc_nodes, rbc_diameter_um, mesh_file
std::vector<KeySpec> rbc_parameters();
Mesh rbc_mesh(const Params& p);

struct Cell {
  std::size_t set;
  std::size_t nodes;
  double gamma;       // IB-DC friction per node, pg/us
  double gamma_rule;  // what the group's rule gives this mesh in this fluid, pg/us
  double mean_edge_um;
  double area_um2;
  double volume_um3;
};

// Adds the cell's point set and membrane effect, centred at `centre_um`.
Cell add_cell(Scene& scene, const Params& p, const Mesh& mesh, const Vec3& centre_um);

}  // namespace cytosol::harness
