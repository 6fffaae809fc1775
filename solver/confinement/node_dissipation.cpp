#include "solver/confinement/node_dissipation.hpp"

#include <cmath>

#include "solver/confinement/node_repulsion.hpp"

namespace cytosol::confinement {

void add_node_dissipation(const particles::DpdDissipative& dpd, const ContactList& near,
                          std::span<const Vec3> nodes_x, std::span<const Vec3> nodes_v,
                          const Domain& domain, std::span<const Vec3> dps_x,
                          std::span<const Vec3> dps_v, std::span<Vec3> f_dp,
                          std::span<Vec3> f_nodes) {
  near.for_each_contact(nodes_x, domain, dps_x, dpd.cutoff_um(),
                        [&](std::size_t i, std::uint32_t j, const Vec3& r, double d2) {
                          const double d = std::sqrt(d2);
                          const Vec3 r_hat = d > 0.0 ? Vec3(r / d) : Vec3::UnitX();
                          const Vec3 f = dpd.force_nN(r_hat, d, dps_v[i] - nodes_v[j]);
                          f_dp[i] += f;
                          f_nodes[j] -= f;
                        });
}

}  // namespace cytosol::confinement
