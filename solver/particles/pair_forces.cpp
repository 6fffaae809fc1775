#include "solver/particles/pair_forces.hpp"

#include <algorithm>
#include <type_traits>

namespace cytosol::particles {
namespace {

template <class Cons, bool kDpd>
struct Kernel {
  const Cons& cons;
  const DpdDissipative& dpd;
  std::span<const Vec3> v;

  Vec3 operator()(const Vec3& r_hat, double d_um, std::uint32_t i, std::uint32_t j) const {
    Vec3 f = Vec3::Zero();
    if constexpr (!std::is_same_v<Cons, NoConservative>) f = cons.force_nN(d_um) * r_hat;
    if constexpr (kDpd) f += dpd.force_nN(r_hat, d_um, v[i] - v[j]);
    return f;
  }
};

}  // namespace

double PairForces::cutoff_um() const {
  return std::max(particles::cutoff_um(conservative), dpd.active() ? dpd.cutoff_um() : 0.0);
}

PairStats add_pair_forces(const PairForces& forces, const NeighbourList& list, const Domain& domain,
                          std::span<const Vec3> v_slot, double close_um, PairSum& sum,
                          std::span<Vec3> f) {
  const double cutoff = forces.cutoff_um();
  if (cutoff == 0.0) return {};
  return std::visit(
      [&](const auto& cons) {
        using Cons = std::decay_t<decltype(cons)>;
        if (forces.dpd.active())
          return sum.run(list, domain, cutoff, close_um,
                         Kernel<Cons, true>{cons, forces.dpd, v_slot}, f);
        return sum.run(list, domain, cutoff, close_um,
                       Kernel<Cons, false>{cons, forces.dpd, v_slot}, f);
      },
      forces.conservative);
}

}  // namespace cytosol::particles
