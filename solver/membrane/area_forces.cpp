#include "solver/membrane/area_forces.hpp"

#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {
namespace {

// OIF's form for one triangle: F_i = strength m_i / sum |m|^2, m_i = h - x_i.
void add_centroid_force(const Triangle& tri, double strength, std::span<const Vec3> x,
                        std::span<Vec3> f) {
  const Vec3 &p0 = x[tri[0]], &p1 = x[tri[1]], &p2 = x[tri[2]];
  const Vec3 h = (p0 + p1 + p2) / 3.0;
  const Vec3 m0 = h - p0, m1 = h - p1, m2 = h - p2;
  const double c = strength / (m0.squaredNorm() + m1.squaredNorm() + m2.squaredNorm());
  f[tri[0]] += c * m0;
  f[tri[1]] += c * m1;
  f[tri[2]] += c * m2;
}

// -grad of (k_al / 4)(A - A0)^2 / A0 for one triangle.
void add_area_gradient_force(const Triangle& tri, double k_al, double area, double A0,
                             std::span<const Vec3> x, std::span<Vec3> f) {
  const Vec3 &p0 = x[tri[0]], &p1 = x[tri[1]], &p2 = x[tri[2]];
  const double c = -0.5 * k_al * (area - A0) / A0;
  f[tri[0]] += c * triangle_area_gradient(p0, p1, p2);
  f[tri[1]] += c * triangle_area_gradient(p1, p2, p0);
  f[tri[2]] += c * triangle_area_gradient(p2, p0, p1);
}

}  // namespace

void add_local_area_forces(const MembraneReference& ref, double k_al, LocalAreaForm form,
                           std::span<const Vec3> x, std::span<Vec3> f) {
  for (std::size_t t = 0; t < ref.triangles.size(); ++t) {
    const Triangle& tri = ref.triangles[t];
    const double area = triangle_area(x[tri[0]], x[tri[1]], x[tri[2]]), A0 = ref.A0_um2[t];
    const bool centroid =
        form == LocalAreaForm::oif || (form == LocalAreaForm::hybrid && area >= A0);
    if (centroid)
      add_centroid_force(tri, k_al * (area - A0), x, f);
    else
      add_area_gradient_force(tri, k_al, area, A0, x, f);
  }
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

void add_global_area_forces(const MembraneReference& ref, double k_ag, double area_um2,
                            std::span<const Vec3> x, std::span<Vec3> f) {
  const double relative_excess = (area_um2 - ref.S0_um2) / ref.S0_um2;
  for (const Triangle& tri : ref.triangles)
    add_centroid_force(tri, k_ag * triangle_area(x[tri[0]], x[tri[1]], x[tri[2]]) * relative_excess,
                       x, f);
}

}  // namespace cytosol
