#pragma once
// The DP-node pairs of one cell within a reach, listed with a skin and reused until the DPs
// and nodes have together moved more than the skin (a Verlet list over NodeGrid): a step
// then reads each DP's few listed nodes instead of binning the membrane and searching 27
// cells around every DP. Each DP's nodes keep the order of a search at the reach on the
// listing's grid (node_grid.hpp), so a held membrane (a seeding's relaxation) sums its
// forces as a search every step would, to the bit; a moving one differs only where a node
// has changed its bin since the listing.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/confinement/bins.hpp"
#include "solver/confinement/node_grid.hpp"
#include "solver/core/domain.hpp"
#include "solver/core/vec.hpp"

namespace cytosol::confinement {

class ContactList {
 public:
  // The skin, as a fraction of the reach: a listing costs about what a step's search
  // over 27 cells did, and a list serves hundreds of steps (bench_rbc phi 0.5: one
  // listing per ~490 steps, 13 in 6,375).
  static constexpr double skin_fraction = 0.2;

  // Lists the pairs within (1 + skin_fraction) reach_um anew when none is listed for these
  // counts and reach, or when the largest DP displacement plus the largest node displacement
  // since the listing exceeds the skin (so that no pair now within reach_um is missing).
  // Throws std::invalid_argument for reach_um <= 0.
  void update(std::span<const Vec3> nodes, const Domain& domain, std::span<const Vec3> dps,
              double reach_um);

  // Calls f(i, j, r, d2) for every listed pair with d2 = |r|^2 < cutoff_um^2 (cutoff_um at
  // most the reach), r = x_i - x_j, the DP in its image nearest the centre of the nodes'
  // box (node_repulsion.hpp); DPs in ascending order, each one's nodes as listed.
  template <class F>
  void for_each_contact(std::span<const Vec3> nodes, const Domain& domain,
                        std::span<const Vec3> dps, double cutoff_um, F&& f) const;

  std::size_t listings() const { return listings_; }  // how often update() listed anew

 private:
  bool stale(std::span<const Vec3> nodes, std::span<const Vec3> dps, double reach_um) const;

  NodeGrid grid_;
  std::vector<std::uint32_t> start_;  // CSR by DP into node_
  std::vector<std::uint32_t> node_;
  std::vector<Vec3> nodes_at_, dps_at_;  // the positions when listed
  double reach_um_ = 0.0;
  std::size_t listings_ = 0;
};

template <class F>
void ContactList::for_each_contact(std::span<const Vec3> nodes, const Domain& domain,
                                   std::span<const Vec3> dps, double cutoff_um, F&& f) const {
  const Vec3 centre = nonempty_node_box(nodes).center();  // as the listing grid's
  const double c2 = cutoff_um * cutoff_um;
  for (std::size_t i = 0; i + 1 < start_.size(); ++i) {
    if (start_[i] == start_[i + 1]) continue;
    const Vec3 p = centre + domain.separation(dps[i], centre);
    for (std::uint32_t s = start_[i]; s < start_[i + 1]; ++s) {
      const std::uint32_t j = node_[s];
      const Vec3 r = p - nodes[j];
      const double d2 = r.squaredNorm();
      if (d2 < c2) f(i, j, r, d2);
    }
  }
}

}  // namespace cytosol::confinement
