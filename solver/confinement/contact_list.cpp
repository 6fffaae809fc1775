#include "solver/confinement/contact_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/confinement/node_repulsion.hpp"

namespace cytosol::confinement {

namespace {
double largest_move_um(std::span<const Vec3> now, const std::vector<Vec3>& then) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < now.size(); ++i) d2 = std::max(d2, (now[i] - then[i]).squaredNorm());
  return std::sqrt(d2);
}
}  // namespace

bool ContactList::stale(std::span<const Vec3> nodes, std::span<const Vec3> dps,
                        double reach_um) const {
  if (listings_ == 0 || reach_um != reach_um_ || nodes.size() != nodes_at_.size() ||
      dps.size() != dps_at_.size())
    return true;
  // Negated: a NaN displacement lists anew (and the grid bins the NaN at its edge).
  return !(largest_move_um(dps, dps_at_) + largest_move_um(nodes, nodes_at_) <=
           skin_fraction * reach_um);
}

void ContactList::update(std::span<const Vec3> nodes, const Domain& domain,
                         std::span<const Vec3> dps, double reach_um) {
  if (!(reach_um > 0.0)) throw std::invalid_argument("ContactList: reach_um must be > 0");
  if (!stale(nodes, dps, reach_um)) return;
  const double listed_um = (1.0 + skin_fraction) * reach_um;
  grid_.build(nodes, reach_um);  // binned as a search at the reach, searched a ring further
  start_.assign(dps.size() + 1, 0);
  node_.clear();
  confinement::for_each_contact(grid_, nodes, domain, dps, listed_um,
                                [&](std::size_t i, std::uint32_t j, const Vec3&, double) {
                                  ++start_[i + 1];
                                  node_.push_back(j);
                                });
  for (std::size_t i = 0; i < dps.size(); ++i) start_[i + 1] += start_[i];
  nodes_at_.assign(nodes.begin(), nodes.end());
  dps_at_.assign(dps.begin(), dps.end());
  reach_um_ = reach_um;
  ++listings_;
}

}  // namespace cytosol::confinement
