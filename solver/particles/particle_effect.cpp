#include "solver/particles/particle_effect.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "solver/particles/measures.hpp"

namespace cytosol::particles {

ParticleParams paper_particles(double r_h_um, double gamma_dpd, std::string_view conservative) {
  if (!(r_h_um > 0.0)) throw std::invalid_argument("particles: r_h_um must be > 0");
  ParticleParams p;
  p.r_h_um = r_h_um;
  p.pair.conservative = paper_conservative(conservative, r_h_um);
  p.pair.dpd =
      DpdDissipative({.gamma_par = gamma_dpd, .gamma_perp = gamma_dpd, .cutoff_um = 2.0 * r_h_um});
  p.wall = mirror_wall(SoftSphere::paper(r_h_um).params());
  p.skin_um = 0.2 * r_h_um;
  return p;
}

ParticleEffect::ParticleEffect(std::size_t set_index, const ParticleParams& params)
    : set_(set_index), params_(params) {
  if (!(params.r_h_um > 0.0)) throw std::invalid_argument("particles: r_h_um must be > 0");
  if (!(params.close_rh >= 0.0)) throw std::invalid_argument("particles: close_rh must be >= 0");
  if (params.wall) wall_.emplace(*params.wall);
  if (params.pair.cutoff_um() > 0.0) list_.emplace(params.pair.cutoff_um(), params.skin_um);
}

const PointSet& ParticleEffect::points(const World& world) const {
  if (set_ >= world.points.size()) {
    std::ostringstream msg;
    msg << "particles: point set " << set_ << " does not exist (the world has "
        << world.points.size() << ")";
    throw std::invalid_argument(msg.str());
  }
  const double cutoff = params_.pair.cutoff_um();
  for (int k = 0; k < 3; ++k)
    if (world.domain.periodic[k] && world.domain.length_um[k] < 2.0 * cutoff) {
      std::ostringstream msg;
      msg << "particles: periodic box edge " << world.domain.length_um[k] << " um on axis " << k
          << " is shorter than twice the pair cutoff " << cutoff << " um (minimum image)";
      throw std::invalid_argument(msg.str());
    }
  return world.points[set_];
}

void ParticleEffect::add_forces(World& world) {
  (void)points(world);
  PointSet& set = world.points[set_];
  if (list_) {
    list_->update(world.domain, set.x);
    if (params_.pair.dpd.active()) {
      const auto order = list_->order();
      v_slot_.resize(set.size());
      const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static) if (n >= kParallelFrom)
      for (std::ptrdiff_t s = 0; s < n; ++s) v_slot_[s] = set.v[order[s]];
    }
    stats_ = add_pair_forces(params_.pair, *list_, world.domain, v_slot_,
                             params_.close_rh * params_.r_h_um, sum_, set.f);
  }
  if (wall_) beyond_walls_ = wall_->add(world.domain, set.x, set.f);
}

double ParticleEffect::dt_bound_us(const World& world) const {
  const PointSet& set = points(world);
  const double cutoff = params_.pair.cutoff_um();
  const double z =
      std::max<double>(1.0, cutoff > 0.0 ? max_partners(world.domain, set.x, cutoff) : 0.0);
  const double m = set.mass_pg;
  double bound = std::numeric_limits<double>::infinity();
  const DpdParams& dpd = params_.pair.dpd.params();
  if (params_.pair.dpd.active()) bound = m / (std::max(dpd.gamma_par, dpd.gamma_perp) * z);

  const auto& cons = params_.pair.conservative;
  double stiffness =
      2.0 * z *
      std::visit(
          [](const auto& f) { return f.stiffness_nN_per_um(contact_distance_um(f.cutoff_um())); },
          cons);
  if (wall_) {
    const auto bounded =
        std::count(world.domain.periodic.begin(), world.domain.periodic.end(), false);
    stiffness +=
        static_cast<double>(bounded) *
        wall_->force().stiffness_nN_per_um(contact_distance_um(wall_->force().cutoff_um()));
  }
  if (stiffness > 0.0) bound = std::min(bound, 2.0 * std::sqrt(m / stiffness));
  return bound;
}

std::string ParticleEffect::health(const World& world) const {
  const PointSet& set = points(world);
  std::ostringstream msg;
  const auto report_non_finite = [&](const std::vector<Vec3>& values, const char* what) {
    const auto bad =
        std::count_if(values.begin(), values.end(), [](const Vec3& v) { return !v.allFinite(); });
    if (bad > 0) msg << bad << " DPs with non-finite " << what << "; ";
  };
  report_non_finite(set.x, "position");
  report_non_finite(set.v, "velocity");
  report_non_finite(set.f, "force");
  if (stats_.close_pairs > 0)
    msg << stats_.close_pairs << " DP pairs closer than " << params_.close_rh
        << " r_h = " << params_.close_rh * params_.r_h_um << " um (min distance " << stats_.d_min_um
        << " um); ";
  if (beyond_walls_ > 0) msg << beyond_walls_ << " DPs on or beyond a wall; ";
  std::string out = msg.str();
  if (!out.empty()) out.resize(out.size() - 2);
  return out;
}

}  // namespace cytosol::particles
