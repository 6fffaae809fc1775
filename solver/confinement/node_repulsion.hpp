#pragma once
// F*_soft between DPs and the nodes of one membrane, node by node as ESPResSo applies its
// soft sphere between a DP and each membrane node (a particle-particle pair): the DP gets
// F*(d) r_hat and the node -F*(d) r_hat, the same computed value, so momentum is conserved
// to round-off. Linear in the DPs: a ContactList holds the nodes within c* of each.
//
// DPs are taken in their periodic image nearest the cell (Domain::separation from the centre
// of the cell's node box): cells are unwrapped, DPs may sit in any image.
//
// What the node distance costs: a DP crossing a triangle meets no force where it is farther
// than c* from all three nodes (edge_rule.hpp closes those holes), and a DP already closer to
// a facet than the facet's neighbour nodes lie below its plane (about l^2 / 2R, l the edge and
// R the curvature radius: ~0.03 um on a 2.5 um sphere) is pushed out through it. Coming from
// inside it meets F*(c*) first, so only a DP placed there (a seed: cell_seeding.hpp keeps
// seeds beyond c*) or driven hard through the barrier gets there; the leak count watches.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "solver/confinement/contact_list.hpp"
#include "solver/confinement/node_grid.hpp"
#include "solver/core/domain.hpp"
#include "solver/particles/soft_sphere.hpp"

namespace cytosol::confinement {

// The image of p nearest to `centre` (p itself on bounded axes).
inline Vec3 nearest_image(const Domain& domain, const Vec3& p, const Vec3& centre) {
  return centre + domain.separation(p, centre);
}

// Calls f(i, j, r, d2) for every DP i and node j with d2 = |r|^2 < c*^2, r = x_i - x_j; a
// c* wider than the grid's cells searches more rings (in the same order).
template <class F>
void for_each_contact(const NodeGrid& grid, std::span<const Vec3> nodes, const Domain& domain,
                      std::span<const Vec3> dps, double c_star_um, F&& f) {
  const Vec3 centre = grid.box().center();
  const Eigen::AlignedBox3d reach(grid.box().min().array() - c_star_um,
                                  grid.box().max().array() + c_star_um);
  const double c2 = c_star_um * c_star_um;
  const int rings = grid.rings(c_star_um);
  for (std::size_t i = 0; i < dps.size(); ++i) {
    const Vec3 p = nearest_image(domain, dps[i], centre);
    if (!reach.contains(p)) continue;
    grid.for_each_candidate(
        p,
        [&](std::uint32_t j) {
          const Vec3 r = p - nodes[j];
          const double d2 = r.squaredNorm();
          if (d2 < c2) f(i, j, r, d2);
        },
        rings);
  }
}

struct Contacts {
  std::size_t count = 0;  // DP-node pairs closer than c*
  std::size_t close = 0;  // of them closer than the close distance asked for
  double d_min_um = std::numeric_limits<double>::infinity();

  void merge(const Contacts& o);
};

// Adds F* to f_dp and the reaction to f_nodes (empty: the nodes are held, no reaction kept).
// A DP closer than 1e-6 c* to a node feels the force at that distance, and one exactly on
// it along +x (as pair_sum.hpp does for two DPs): finite, in a fixed direction.
Contacts add_node_repulsion(const particles::SoftSphere& force, const ContactList& near,
                            std::span<const Vec3> nodes, const Domain& domain,
                            std::span<const Vec3> dps, std::span<Vec3> f_dp,
                            std::span<Vec3> f_nodes, double close_um);

}  // namespace cytosol::confinement
