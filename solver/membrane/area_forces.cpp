#include "solver/membrane/area_forces.hpp"

#include <array>

#include "solver/membrane/volume_force.hpp"
#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {
namespace {

// OIF's form for one triangle: F_i = strength m_i / sum |m|^2, m_i = h - x_i.
void add_centroid_force(const Triangle& tri, double strength, std::span<const Vec3> x,
                        std::array<Vec3, 3>& on) {
  const Vec3 &p0 = x[tri[0]], &p1 = x[tri[1]], &p2 = x[tri[2]];
  const Vec3 h = (p0 + p1 + p2) / 3.0;
  const Vec3 m0 = h - p0, m1 = h - p1, m2 = h - p2;
  const double c = strength / (m0.squaredNorm() + m1.squaredNorm() + m2.squaredNorm());
  on[0] += c * m0;
  on[1] += c * m1;
  on[2] += c * m2;
}

// -grad of (k_al / 4)(A - A0)^2 / A0 for one triangle with twice-area normal n: the gradient
// of A at vertex i is half the opposite edge turned in-plane away from it, 0.5 n_hat x edge.
void add_area_gradient_force(const Triangle& tri, double k_al, double area, double A0,
                             const Vec3& n, std::span<const Vec3> x, std::array<Vec3, 3>& on) {
  const Vec3 &p0 = x[tri[0]], &p1 = x[tri[1]], &p2 = x[tri[2]];
  const Vec3 half_n_hat = (0.25 / area) * n;
  const double c = -0.5 * k_al * (area - A0) / A0;
  on[0] += c * half_n_hat.cross(p2 - p1);
  on[1] += c * half_n_hat.cross(p0 - p2);
  on[2] += c * half_n_hat.cross(p1 - p0);
}

}  // namespace

void add_triangle_forces(const MembraneReference& ref, const MembraneParams& p,
                         const CellGeometry& g, std::span<const Vec3> x, std::span<Vec3> f) {
  const double relative_excess = p.k_ag != 0.0 ? (g.total_area_um2 - ref.S0_um2) / ref.S0_um2 : 0.0;
  const double per_normal = p.k_v != 0.0 ? volume_force_per_normal(ref, p.k_v, g.volume_um3) : 0.0;
  for (std::size_t t = 0; t < ref.triangles.size(); ++t) {
    const Triangle& tri = ref.triangles[t];
    const double area = g.area_um2[t], A0 = ref.A0_um2[t];
    const Vec3 push = per_normal * g.normal[t];
    std::array<Vec3, 3> on = {push, push, push};
    bool centroid = p.k_ag != 0.0;
    double strength = p.k_ag * area * relative_excess;
    if (p.k_al != 0.0) {
      const LocalAreaForm form = p.local_area;
      if (form == LocalAreaForm::oif || (form == LocalAreaForm::hybrid && area >= A0)) {
        centroid = true;
        strength += p.k_al * (area - A0);
      } else {
        add_area_gradient_force(tri, p.k_al, area, A0, g.normal[t], x, on);
      }
    }
    if (centroid) add_centroid_force(tri, strength, x, on);
    for (int k = 0; k < 3; ++k) f[tri[k]] += on[k];
  }
}

void add_local_area_forces(const MembraneReference& ref, double k_al, LocalAreaForm form,
                           std::span<const Vec3> x, std::span<Vec3> f) {
  CellGeometry g;
  measure_cell(x, ref.triangles, g);
  MembraneParams p;
  p.k_al = k_al;
  p.local_area = form;
  add_triangle_forces(ref, p, g, x, f);
}

double local_area_energy(const MembraneReference& ref, double k_al, std::span<const Vec3> x) {
  double e = 0.0;
  for (std::size_t t = 0; t < ref.triangles.size(); ++t) {
    const Triangle& tri = ref.triangles[t];
    const double excess = triangle_area(x[tri[0]], x[tri[1]], x[tri[2]]) - ref.A0_um2[t];
    e += 0.25 * k_al * excess * excess / ref.A0_um2[t];
  }
  return e;
}

}  // namespace cytosol
