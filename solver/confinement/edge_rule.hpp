#pragma once
// The paper's rule for c*_soft (Section 4): "large enough so that the DPs cannot slip
// through any of the triangles", with "the average length of the edges in the relaxed mesh"
// as a reasonable value.
//
// With the node-based repulsion (node_repulsion.hpp) a DP crossing a triangle feels a force
// only while some node is closer than c*. The point of a triangle farthest from its nearest
// node lies at the triangle's covering radius rho: its circumradius when it has no obtuse
// angle (equilateral: edge / sqrt 3), else the larger of the two points where the shorter
// edges' perpendicular bisectors meet the longest edge. The rule checked: c* > max rho over
// the triangles, i.e. no force-free hole anywhere in the membrane. It asks less than
// c* >= mean edge (rho ~ 0.58 edge): the paper's own outer interaction, c* = 1.25 r_h =
// 0.625 um on the 304-node sphere of mean edge 0.66 um, passes it but not the mean edge.
// A hole-free membrane still leaks under enough DP pressure (F* is finite at the barrier).
#include <span>
#include <string>

#include "solver/mesh/mesh.hpp"

namespace cytosol::confinement {

// The covering radius of a triangle: max over its points of the distance to its nearest vertex.
double covering_radius_um(const Vec3& a, const Vec3& b, const Vec3& c);

// The membrane's largest force-free hole: the largest covering radius over its triangles, on
// nodes as they are now (a cell's own nodes, unfolded), and the triangle where it is.
struct Hole {
  double radius_um = 0.0;
  int triangle = -1;
};
Hole largest_hole(std::span<const Vec3> nodes, std::span<const Triangle> triangles);

struct EdgeRule {
  double c_star_um = 0.0;
  double mean_edge_um = 0.0;
  double max_edge_um = 0.0;
  double max_gap_um = 0.0;  // the largest covering radius
  int gap_triangle = -1;    // where it is
  bool holds = false;       // c* > max_gap_um
  std::string message;      // what was compared, whether it holds or not
};

EdgeRule check_edge_rule(const Mesh& relaxed, double c_star_um);

// Throws std::invalid_argument with the rule's message unless it holds; else returns it.
EdgeRule require_edge_rule(const Mesh& relaxed, double c_star_um);

}  // namespace cytosol::confinement
