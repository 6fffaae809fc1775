#include "solver/confinement/edge_rule.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solver/mesh/edges.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/mesh/triangle_geometry.hpp"

namespace cytosol::confinement {

double covering_radius_um(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Squared edges opposite each vertex, longest last.
  std::array<double, 3> e2{(b - c).squaredNorm(), (c - a).squaredNorm(), (a - b).squaredNorm()};
  std::sort(e2.begin(), e2.end());
  const double area = triangle_area(a, b, c);
  if (e2[2] <= e2[0] + e2[1])  // no obtuse angle: the circumcentre is in the triangle
    return std::sqrt(e2[0] * e2[1] * e2[2]) / (4.0 * area);
  // The bisector of a shorter edge x meets the longest edge L at x / (2 cos) from their
  // shared vertex: x^2 L / (x^2 + L^2 - y^2), y the third edge.
  const double longest = std::sqrt(e2[2]);
  const auto meet = [&](double x2, double y2) { return x2 * longest / (x2 + e2[2] - y2); };
  return std::max(meet(e2[0], e2[1]), meet(e2[1], e2[0]));
}

Hole largest_hole(std::span<const Vec3> nodes, std::span<const Triangle> triangles) {
  Hole out;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    const double rho = covering_radius_um(nodes[tri[0]], nodes[tri[1]], nodes[tri[2]]);
    if (rho > out.radius_um) out = {rho, static_cast<int>(t)};
  }
  return out;
}

EdgeRule check_edge_rule(const Mesh& relaxed, double c_star_um) {
  EdgeRule r;
  r.c_star_um = c_star_um;
  r.mean_edge_um = mean_edge_length(relaxed);
  for (const auto& [u, v] : unique_edges(relaxed.triangles))
    r.max_edge_um = std::max(r.max_edge_um, (relaxed.nodes[u] - relaxed.nodes[v]).norm());
  const Hole hole = largest_hole(relaxed.nodes, relaxed.triangles);
  r.max_gap_um = hole.radius_um;
  r.gap_triangle = hole.triangle;
  r.holds = c_star_um > r.max_gap_um;
  std::ostringstream msg;
  msg << "c*_soft = " << c_star_um << " um";
  if (r.holds)
    msg << " closes every triangle (the point farthest from the nodes lies " << r.max_gap_um
        << " um from its nearest)";
  else
    msg << " is too small: a DP can slip through triangle " << r.gap_triangle << " at a point "
        << r.max_gap_um << " um from its nearest node, where it feels no F*_soft (need c* > "
        << r.max_gap_um << " um)";
  msg << "; mean edge " << r.mean_edge_um << " um (c*/mean = " << c_star_um / r.mean_edge_um
      << ", the paper's reasonable value is 1), max edge " << r.max_edge_um << " um";
  r.message = msg.str();
  return r;
}

EdgeRule require_edge_rule(const Mesh& relaxed, double c_star_um) {
  EdgeRule r = check_edge_rule(relaxed, c_star_um);
  if (!r.holds) throw std::invalid_argument("confinement: " + r.message);
  return r;
}

}  // namespace cytosol::confinement
