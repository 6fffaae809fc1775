#include "solver/membrane/membrane_model.hpp"

#include <stdexcept>
#include <string>

#include "solver/membrane/area_forces.hpp"
#include "solver/membrane/bending.hpp"
#include "solver/membrane/cell_geometry.hpp"
#include "solver/membrane/edge_forces.hpp"
#include "solver/membrane/stretching.hpp"
#include "solver/membrane/volume_force.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol {
namespace {

void require_size(const char* what, std::size_t got, int nodes) {
  if (got != static_cast<std::size_t>(nodes))
    throw std::invalid_argument(std::string("membrane ") + what + " has " + std::to_string(got) +
                                " entries, the mesh " + std::to_string(nodes) + " nodes");
}

MembraneParams validated(const MembraneParams& p) {
  validate(p);
  return p;
}

}  // namespace

MembraneModel::MembraneModel(const Mesh& relaxed, const MembraneParams& params)
    : ref_(relaxed_reference(relaxed)),
      params_(validated(params)),
      stiffness_(stiffness_bound(ref_, params_)) {}

void MembraneModel::add_forces(std::span<const Vec3> x, std::span<const Vec3> v,
                               std::span<Vec3> f) const {
  const MembraneParams& p = params_;
  require_size("positions", x.size(), nodes());
  require_size("forces", f.size(), nodes());
  if (p.k_visc != 0.0 || !v.empty()) require_size("velocities", v.size(), nodes());
  // The triangles' normals and areas once per cell and step, for every term that reads them;
  // one scratch per thread, since one model serves the cells of every thread.
  thread_local CellGeometry g;
  const bool edges = p.k_s != 0.0 || p.k_slin != 0.0 || p.k_b != 0.0 || p.k_visc != 0.0;
  const bool triangles = p.k_al != 0.0 || p.k_ag != 0.0 || p.k_v != 0.0;
  if (triangles || p.k_b != 0.0) measure_cell(x, ref_.triangles, g);
  if (edges) add_edge_forces(ref_, p, g, x, v, f);
  if (triangles) add_triangle_forces(ref_, p, g, x, f);
}

double MembraneModel::energy(std::span<const Vec3> x) const {
  require_size("positions", x.size(), nodes());
  const MembraneParams& p = params_;
  const double volume = p.k_v != 0.0 ? area_and_volume(x, ref_.triangles).volume_um3 : ref_.V0_um3;
  const double local_area =
      p.local_area == LocalAreaForm::gradient ? local_area_energy(ref_, p.k_al, x) : 0.0;
  return stretching_energy(ref_, p.k_s, p.k_slin, x) + bending_energy(ref_, p.k_b, x) + local_area +
         volume_energy(ref_, p.k_v, volume);
}

}  // namespace cytosol
