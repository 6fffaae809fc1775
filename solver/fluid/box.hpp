#pragma once
// The lattice box: node numbering (x fastest), periodic wrap, and which links
// cross a wall. Knows nothing of populations or precision.
//
// Populations are stored by site: each row of nx nodes gets a ghost site at each
// end (x = -1 and x = nx), so a sweep can treat the whole row as one run of
// nodes; what the ghosts must hold is the sweep's business (lb_step.cpp).
#include <array>
#include <cstdint>

#include "solver/fluid/d3q19.hpp"
#include "solver/fluid/fluid.hpp"

namespace cytosol {

// Where the population arriving at a node along c_q comes from.
struct PullLink {
  std::int64_t site;  // the upstream site x - c_q, wrapped on periodic axes
  bool bounced;       // the link crosses a wall: the population is the node's own
                      // opposite one, reflected half-way
  double shift;       // moving-wall term 6 w_q rho0 (c_q . u_wall) with rho0 = 1,
                      // added when bounced
};

class Box {
 public:
  explicit Box(const FluidParams& p) : n_(p.n), walls_(p.walls) {}

  const std::array<int, 3>& n() const { return n_; }
  std::int64_t nodes() const { return std::int64_t{n_[0]} * n_[1] * n_[2]; }
  int rows() const { return n_[1] * n_[2]; }
  bool periodic(int axis) const { return !walls_[axis].present; }

  // Index of a node in the per-node arrays (fields, forces).
  std::int64_t node(int x, int y, int z) const {
    return x + std::int64_t{n_[0]} * (y + std::int64_t{n_[1]} * z);
  }
  std::int64_t row_start(int row) const { return std::int64_t{row} * n_[0]; }
  // Index of a site in the population arrays; x from -1 (ghost) to nx (ghost).
  std::int64_t site(int x, int y, int z) const {
    return x + 1 + std::int64_t{n_[0] + 2} * (y + std::int64_t{n_[1]} * z);
  }
  std::int64_t site_of(std::int64_t node) const { return node + 1 + 2 * (node / n_[0]); }
  std::int64_t row_first_site(int row) const { return std::int64_t{row} * (n_[0] + 2); }
  std::int64_t sites() const { return std::int64_t{n_[0] + 2} * rows(); }

  // The true link of node (x, y, z) along c_q.
  PullLink pull(int x, int y, int z, int q) const { return link(x, y, z, q, true); }
  // The link of the row's interior, extrapolated to its ends: x - c_q is taken as
  // it is (a ghost site at the ends), only y and z wrap or bounce.
  PullLink row_pull(int x, int y, int z, int q) const { return link(x, y, z, q, false); }

 private:
  PullLink link(int x, int y, int z, int q, bool across_x) const {
    const int at[3] = {x, y, z};
    int from[3];
    int walls_crossed = 0;
    double cu_wall = 0.0;
    for (int a = 0; a < 3; ++a) {
      from[a] = at[a] - d3q19::c[q][a];
      if ((a == 0 && !across_x) || (from[a] >= 0 && from[a] < n_[a])) continue;
      if (periodic(a)) {
        from[a] += from[a] < 0 ? n_[a] : -n_[a];
        continue;
      }
      const Vec3& u = from[a] < 0 ? walls_[a].u_low : walls_[a].u_high;
      cu_wall += d3q19::c[q][0] * u[0] + d3q19::c[q][1] * u[1] + d3q19::c[q][2] * u[2];
      ++walls_crossed;
    }
    if (walls_crossed == 0) return {site(from[0], from[1], from[2]), false, 0.0};
    // An edge link leaving through two walls at once sees their mean velocity.
    return {site(x, y, z), true, 6.0 * d3q19::w[q] * cu_wall / walls_crossed};
  }

  std::array<int, 3> n_;
  std::array<WallPlanes, 3> walls_;
};

}  // namespace cytosol
