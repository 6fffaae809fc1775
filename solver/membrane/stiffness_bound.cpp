#include "solver/membrane/stiffness_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "solver/mesh/dihedral_angle.hpp"
#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol {
namespace {

// Row sums of a rank-one term c a_i b_j^T over all nodes: c |a_i| sum_j |b_j|.
void add_rank_one(double c, const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                  std::vector<double>& row) {
  double b_sum = 0.0;
  for (const Vec3& v : b) b_sum += v.norm();
  for (std::size_t i = 0; i < row.size(); ++i) row[i] += c * a[i].norm() * b_sum;
}

}  // namespace

StiffnessBound stiffness_bound(const MembraneReference& ref, const MembraneParams& p) {
  const auto& x = ref.x0_um;
  const std::size_t n = x.size();
  std::vector<double> row(n, 0.0), damping(n, 0.0);
  for (const EdgeWings& e : ref.edges) {
    for (int i : {e.b, e.c}) {
      row[i] += 2.0 * (p.k_s + p.k_slin);
      damping[i] += 2.0 * p.k_visc;
    }
    const auto g = dihedral_angle_gradient(x[e.a], x[e.b], x[e.c], x[e.d]).d_theta;
    const double g_sum = g[0].norm() + g[1].norm() + g[2].norm() + g[3].norm();
    const int node[4] = {e.a, e.b, e.c, e.d};
    for (int k = 0; k < 4; ++k) row[node[k]] += p.k_b * g[k].norm() * g_sum;
  }
  std::vector<Vec3> grad_s(n, Vec3::Zero()), grad_v(n, Vec3::Zero()), u(n, Vec3::Zero());
  for (const Triangle& t : ref.triangles) {
    const Vec3 h = (x[t[0]] + x[t[1]] + x[t[2]]) / 3.0;
    double m2 = 0.0, grad_a_sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      m2 += (h - x[t[k]]).squaredNorm();
      grad_a_sum += 0.5 * (x[t[(k + 1) % 3]] - x[t[(k + 2) % 3]]).norm();
    }
    const double area = triangle_area(x[t[0]], x[t[1]], x[t[2]]);
    const Vec3 area_normal = 0.5 * twice_area_normal(x[t[0]], x[t[1]], x[t[2]]);
    for (int k = 0; k < 3; ++k) {
      const int i = t[k];
      const Vec3 m = h - x[i];
      // oif: k_al |m_i| sum_j |grad_j A| / sum |m|^2; gradient: the rank-one Hessian
      // (k_al / 2 A0) grad_i A grad_j A^T at rest; hybrid: the larger.
      const double oif_row = p.k_al * m.norm() * grad_a_sum / m2;
      const double gradient_row =
          0.25 * p.k_al * (x[t[(k + 1) % 3]] - x[t[(k + 2) % 3]]).norm() * grad_a_sum / area;
      row[i] += p.local_area == LocalAreaForm::oif        ? oif_row
                : p.local_area == LocalAreaForm::gradient ? gradient_row
                                                          : std::max(oif_row, gradient_row);
      u[i] += area * m / m2;
      grad_s[i] += triangle_area_gradient(x[i], x[t[(k + 1) % 3]], x[t[(k + 2) % 3]]);
      grad_v[i] += area_normal / 3.0;
    }
  }
  add_rank_one(p.k_ag / ref.S0_um2, u, grad_s, row);
  add_rank_one(p.k_v / ref.V0_um3, grad_v, grad_v, row);
  return {*std::max_element(row.begin(), row.end()),
          *std::max_element(damping.begin(), damping.end())};
}

double explicit_dt_bound_us(const StiffnessBound& bound, double mass_pg) {
  double dt = std::numeric_limits<double>::infinity();
  if (bound.stiffness_nN_um > 0.0) dt = 2.0 * std::sqrt(mass_pg / bound.stiffness_nN_um);
  if (bound.damping_nN_us_um > 0.0) dt = std::min(dt, 2.0 * mass_pg / bound.damping_nN_us_um);
  return dt;
}

}  // namespace cytosol
