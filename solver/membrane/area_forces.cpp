#include "solver/membrane/area_forces.hpp"

#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {
namespace {

// Both terms: F_i = c(A_T) m_i / sum |m|^2 over every triangle, with the
// strength c of each term as a function of the triangle index and its area.
template <class Strength>
void add_centroid_forces(const MembraneReference& ref, std::span<const Vec3> x, std::span<Vec3> f,
                         Strength strength) {
  for (std::size_t t = 0; t < ref.triangles.size(); ++t) {
    const Triangle& tri = ref.triangles[t];
    const Vec3 &p0 = x[tri[0]], &p1 = x[tri[1]], &p2 = x[tri[2]];
    const Vec3 h = (p0 + p1 + p2) / 3.0;
    const Vec3 m0 = h - p0, m1 = h - p1, m2 = h - p2;
    const double c = strength(t, triangle_area(p0, p1, p2)) /
                     (m0.squaredNorm() + m1.squaredNorm() + m2.squaredNorm());
    f[tri[0]] += c * m0;
    f[tri[1]] += c * m1;
    f[tri[2]] += c * m2;
  }
}

}  // namespace

void add_local_area_forces(const MembraneReference& ref, double k_al, std::span<const Vec3> x,
                           std::span<Vec3> f) {
  add_centroid_forces(ref, x, f,
                      [&](std::size_t t, double area) { return k_al * (area - ref.A0_um2[t]); });
}

void add_global_area_forces(const MembraneReference& ref, double k_ag, double area_um2,
                            std::span<const Vec3> x, std::span<Vec3> f) {
  const double relative_excess = (area_um2 - ref.S0_um2) / ref.S0_um2;
  add_centroid_forces(ref, x, f,
                      [&](std::size_t, double area) { return k_ag * area * relative_excess; });
}

}  // namespace cytosol
