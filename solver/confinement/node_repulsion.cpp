#include "solver/confinement/node_repulsion.hpp"

#include <algorithm>
#include <cmath>

namespace cytosol::confinement {

void Contacts::merge(const Contacts& o) {
  count += o.count;
  close += o.close;
  d_min_um = std::min(d_min_um, o.d_min_um);
}

Contacts add_node_repulsion(const particles::SoftSphere& force, const ContactList& near,
                            std::span<const Vec3> nodes, const Domain& domain,
                            std::span<const Vec3> dps, std::span<Vec3> f_dp,
                            std::span<Vec3> f_nodes, double close_um) {
  const double c_star = force.cutoff_um();
  const double d_floor = 1e-6 * c_star;
  Contacts out;
  double d2_min = std::numeric_limits<double>::infinity();
  near.for_each_contact(nodes, domain, dps, c_star,
                        [&](std::size_t i, std::uint32_t j, const Vec3& r, double d2) {
                          ++out.count;
                          if (d2 < close_um * close_um) ++out.close;
                          d2_min = std::min(d2_min, d2);
                          const double d = std::sqrt(d2);
                          const Vec3 r_hat = d > 0.0 ? Vec3(r / d) : Vec3::UnitX();
                          const Vec3 f = force.force_nN(std::max(d, d_floor)) * r_hat;
                          f_dp[i] += f;
                          if (!f_nodes.empty()) f_nodes[j] -= f;
                        });
  out.d_min_um = std::sqrt(d2_min);
  return out;
}

}  // namespace cytosol::confinement
