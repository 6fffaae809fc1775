#pragma once
// The "particles" effect: DP-DP pair forces (a conservative force and DPD) and DP-wall
// repulsion on one point set, world.points[set_index].
//
// Fixed points (PointSet::fixed) take part in pairs like any other; the scene does not move
// them. Forces are added to PointSet::f, which the scene clears each step.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "solver/particles/neighbour_list.hpp"
#include "solver/particles/pair_forces.hpp"
#include "solver/particles/walls.hpp"
#include "solver/scene/effect.hpp"
#include "solver/scene/world.hpp"

namespace cytosol::particles {

struct ParticleParams {
  double r_h_um = 0.2;
  PairForces pair;
  // Walls at the faces of the bounded axes; nullopt: none (the DPs are confined otherwise).
  std::optional<SoftSphereParams> wall;
  double skin_um = 0.04;  // Verlet skin: the list is rebuilt after a DP moved skin / 2
  double close_rh = 0.1;  // watchdog: DP pairs closer than close_rh r_h are unphysical
};

// The paper's suspension for DPs of radius r_h: `conservative` ("soft_sphere", "hat", "none")
// with Table A3 values, DPD with gamma_par = gamma_perp = gamma_dpd (nN s/m), all cutoffs
// 2 r_h, mirror-image walls (walls.hpp) and a skin of 0.2 r_h.
ParticleParams paper_particles(double r_h_um, double gamma_dpd, std::string_view conservative);

class ParticleEffect final : public Effect {
 public:
  ParticleEffect(std::size_t set_index, const ParticleParams& params);

  static constexpr std::string_view kName = "particles";
  std::string_view name() const override { return kName; }
  void add_forces(World& world) override;
  // min of the DPD friction and conservative stiffness bounds (Gershgorin, z_max = most
  // partners within the cutoff of any DP now, at least 1, m the DP mass):
  //   DPD:          dt < m / (gamma z_max)                   (gamma = max(gamma_par, gamma_perp))
  //   conservative: dt < 2 sqrt(m / (2 z_max k + n_walls k_wall))
  // k: stiffness -dF/dd at the contact distance 0.9 c (conservative.hpp), n_walls the
  // number of bounded axes. Throws std::invalid_argument for a world it cannot act on.
  double dt_bound_us(const World& world) const override;
  // Non-finite position, velocity or force; DP pairs closer than close_rh r_h (count and
  // minimum distance, from the last add_forces); DPs beyond a wall.
  std::string health(const World& world) const override;

  const ParticleParams& params() const { return params_; }
  std::size_t set_index() const { return set_; }
  const PairStats& last_pairs() const { return stats_; }
  std::size_t list_builds() const { return list_ ? list_->builds() : 0; }

 private:
  const PointSet& points(const World& world) const;

  std::size_t set_;
  ParticleParams params_;
  std::optional<WallRepulsion> wall_;
  std::optional<NeighbourList> list_;  // none without pair forces
  PairSum sum_;
  std::vector<Vec3> v_slot_;
  PairStats stats_;
  std::size_t beyond_walls_ = 0;
};

}  // namespace cytosol::particles
