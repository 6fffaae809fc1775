#pragma once
// Is a point inside a closed, outward-oriented triangulated surface (mesh.hpp)? The leak
// count of the DPs confined in a cell.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/mesh/mesh.hpp"

namespace cytosol::confinement {

// The generalized winding number: the solid angle the surface subtends at p over 4 pi, one
// Van Oosterom-Strackee term per triangle. 1 inside, 0 outside, 1/2 on the surface; exact to
// round-off anywhere off it, however the ray geometry falls. O(triangles) per point.
double winding_number(const Vec3& p, std::span<const Vec3> nodes,
                      std::span<const Triangle> triangles);

// The fast test for many points against one surface: a ray from p along +z sums the signed
// crossings (+1 through a triangle facing up, -1 facing down; 1 inside, 0 outside) with the
// triangles over p's column, found in an xy grid of bins (about 20 per point). A ray that
// passes within 1e-9 of the mesh size of a triangle's edge, or meets a triangle at p, is the
// one place where parity can go wrong: such a point takes winding_number instead.
// Holds views of nodes and triangles: they must outlive the test and not move.
class InsideTest {
 public:
  InsideTest(std::span<const Vec3> nodes, std::span<const Triangle> triangles);
  bool inside(const Vec3& p) const;

 private:
  std::span<const Vec3> nodes_;
  std::span<const Triangle> triangles_;
  Eigen::AlignedBox3d box_;
  double eps_um_ = 0.0;
  double inv_bin_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;     // CSR over bins (x fastest)
  std::vector<std::uint32_t> triangle_;  // triangle indices by bin
};

// How many of the points are not inside the surface (in parallel over the points).
std::size_t count_outside(std::span<const Vec3> nodes, std::span<const Triangle> triangles,
                          std::span<const Vec3> points);

}  // namespace cytosol::confinement
