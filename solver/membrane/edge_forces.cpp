#include "solver/membrane/edge_forces.hpp"

#include "solver/membrane/stretching.hpp"
#include "solver/membrane/viscosity.hpp"
#include "solver/mesh/dihedral_angle.hpp"

namespace cytosol {

void add_edge_forces(const MembraneReference& ref, const MembraneParams& p, const CellGeometry& g,
                     std::span<const Vec3> x, std::span<const Vec3> v, std::span<Vec3> f) {
  const bool stretching = p.k_s != 0.0 || p.k_slin != 0.0;
  for (std::size_t i = 0; i < ref.edges.size(); ++i) {
    const EdgeWings& w = ref.edges[i];
    const Vec3 bc = x[w.b] - x[w.c];
    const double length = bc.norm();
    // The pair force along the edge, F_C = -F_B, and bending's share on B and C.
    Vec3 pair = Vec3::Zero(), on_b = Vec3::Zero(), on_c = Vec3::Zero();
    if (stretching) pair += stretching_force_on_b(bc, length, ref.r0_um[i], p.k_s, p.k_slin);
    if (p.k_visc != 0.0) pair += viscous_force_on_b(bc, v[w.b], v[w.c], p.k_visc);
    if (p.k_b != 0.0) {
      const DihedralGradient h =
          dihedral_angle_gradient(x[w.a], x[w.b], x[w.c], x[w.d],
                                  {g.normal[w.t_abc], g.normal[w.t_dcb], g.inv_normal_sq[w.t_abc],
                                   g.inv_normal_sq[w.t_dcb], length});
      const double k = -p.k_b * (h.theta - ref.theta0[i]);
      f[w.a] += k * h.d_theta[0];
      on_b = k * h.d_theta[1];
      on_c = k * h.d_theta[2];
      f[w.d] += k * h.d_theta[3];
    }
    f[w.b] += pair + on_b;
    f[w.c] += on_c - pair;
  }
}

}  // namespace cytosol
