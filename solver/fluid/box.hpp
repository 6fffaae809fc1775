#pragma once
// The lattice box: node numbering (x fastest), periodic wrap, and which links
// cross a wall. Knows nothing of populations or precision.
#include <array>
#include <cstdint>

#include "solver/fluid/d3q19.hpp"
#include "solver/fluid/fluid.hpp"

namespace cytosol {

// Where the population arriving at a node along c_q comes from.
struct PullLink {
  std::int64_t node;  // the upstream node x - c_q, wrapped on periodic axes
  bool bounced;       // the link crosses a wall: the population is the node's own
                      // opposite one, reflected half-way
  double shift;       // moving-wall term 6 w_q rho0 (c_q . u_wall), added when bounced
};

class Box {
 public:
  explicit Box(const FluidParams& p);

  const std::array<int, 3>& n() const { return n_; }
  std::int64_t nodes() const { return std::int64_t{n_[0]} * n_[1] * n_[2]; }
  int rows() const { return n_[1] * n_[2]; }
  bool periodic(int axis) const { return !walls_[axis].present; }
  std::int64_t node(int x, int y, int z) const {
    return x + std::int64_t{n_[0]} * (y + std::int64_t{n_[1]} * z);
  }
  std::int64_t row_start(int row) const { return std::int64_t{row} * n_[0]; }

  PullLink pull(int x, int y, int z, int q) const {
    const int at[3] = {x, y, z};
    int from[3];
    int walls_crossed = 0;
    double cu_wall = 0.0;
    for (int a = 0; a < 3; ++a) {
      from[a] = at[a] - d3q19::c[q][a];
      if (from[a] >= 0 && from[a] < n_[a]) continue;
      if (periodic(a)) {
        from[a] += from[a] < 0 ? n_[a] : -n_[a];
        continue;
      }
      const Vec3& u = from[a] < 0 ? walls_[a].u_low : walls_[a].u_high;
      cu_wall += d3q19::c[q][0] * u[0] + d3q19::c[q][1] * u[1] + d3q19::c[q][2] * u[2];
      ++walls_crossed;
    }
    if (walls_crossed == 0) return {node(from[0], from[1], from[2]), false, 0.0};
    // An edge link leaving through two walls at once sees their mean velocity.
    return {node(x, y, z), true, 6.0 * d3q19::w[q] * cu_wall / walls_crossed};
  }

 private:
  std::array<int, 3> n_;
  std::array<WallPlanes, 3> walls_;
};

inline Box::Box(const FluidParams& p) : n_(p.n), walls_(p.walls) {}

}  // namespace cytosol
