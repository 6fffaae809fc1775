#include "solver/particles/seeding.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "solver/core/ball.hpp"
#include "solver/particles/neighbour_list.hpp"
#include "solver/particles/pair_forces.hpp"
#include "solver/particles/walls.hpp"

namespace cytosol::particles {

std::size_t particle_count(double phi, double volume_um3, double r_h_um) {
  if (!(phi >= 0.0 && phi < 1.0)) throw std::invalid_argument("seeding: phi must be in [0, 1)");
  if (!(volume_um3 > 0.0)) throw std::invalid_argument("seeding: box volume must be > 0");
  if (!(r_h_um > 0.0)) throw std::invalid_argument("seeding: r_h_um must be > 0");
  return static_cast<std::size_t>(std::llround(phi * volume_um3 / ball_volume(r_h_um)));
}

std::vector<Vec3> seed_uniform(const Domain& box, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto unit = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Vec3> x(n);
  for (Vec3& p : x)
    for (int k = 0; k < 3; ++k) p[k] = unit() * box.length_um[k];
  if (n == 0) return x;
  // In cell order (about one point per cell): neighbours get nearby indices, which keeps
  // the gathers of every later step in cache.
  CellGrid grid;
  grid.build(box, std::cbrt(box.volume_um3() / static_cast<double>(n)), x);
  std::vector<Vec3> sorted(n);
  for (std::size_t s = 0; s < n; ++s) sorted[s] = x[grid.order()[s]];
  return sorted;
}

RelaxParams paper_relaxation(double r_h_um) {
  RelaxParams p;
  p.r_h_um = r_h_um;
  p.conservative = SoftSphere::paper(r_h_um);
  p.wall = mirror_wall(SoftSphere::paper(r_h_um).params());
  return p;
}

RelaxResult relax(const Domain& box, std::span<Vec3> x, const RelaxParams& params) {
  if (is_none(params.conservative))
    throw std::invalid_argument("relax: needs a conservative force");
  if (!(params.contact_step_rh > 0.0 && params.max_step_rh > 0.0))
    throw std::invalid_argument("relax: contact_step_rh and max_step_rh must be > 0");
  if (!(params.progress_window > 0 && params.patience_iterations >= params.progress_window))
    throw std::invalid_argument("relax: needs 0 < progress_window <= patience_iterations");
  const PairForces forces{.conservative = params.conservative};
  const double cutoff = forces.cutoff_um();
  const double f_contact = std::visit(
      [&](const auto& f) { return f.force_nN(contact_distance_um(cutoff)); }, params.conservative);
  const double mobility = params.contact_step_rh * params.r_h_um / f_contact;  // um / nN
  const double max_step = params.max_step_rh * params.r_h_um;
  const double tol = params.force_tol_rel * f_contact;
  std::optional<WallRepulsion> wall;
  if (params.wall) wall.emplace(*params.wall);

  NeighbourList list(cutoff, params.skin_rh * params.r_h_um);
  PairSum sum;
  std::vector<Vec3> f(x.size());
  const auto n = static_cast<std::ptrdiff_t>(x.size());
  RelaxResult out;
  double pairs_window_ago = 0.0;  // pairs closer than 2 r_h one progress_window back
  for (;; ++out.iterations) {
    std::fill(f.begin(), f.end(), Vec3::Zero());
    list.update(box, x);
    add_pair_forces(forces, list, box, {}, 0.0, sum, f);
    if (wall) wall->add(box, x, f);
    if (params.extra_forces) params.extra_forces(x, f);
    double f2_max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : f2_max) if (n >= kParallelFrom)
    for (std::ptrdiff_t i = 0; i < n; ++i) f2_max = std::max(f2_max, f[i].squaredNorm());
    out.max_force_nN = std::sqrt(f2_max);
    out.converged = out.max_force_nN < tol;
    if (out.converged || out.iterations >= params.max_iterations) break;
    if (out.iterations >= params.patience_iterations - params.progress_window &&
        out.iterations % params.progress_window == 0) {
      const std::size_t pairs = measure_overlap(box, x, params.r_h_um).n_pairs;
      const bool falling =
          static_cast<double>(pairs) < (1.0 - params.progress_fraction) * pairs_window_ago;
      if (out.iterations >= params.patience_iterations && !falling) break;
      pairs_window_ago = static_cast<double>(pairs);
    }
#pragma omp parallel for schedule(static) if (n >= kParallelFrom)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      Vec3 step = mobility * f[i];
      const double len = step.norm();
      if (len > max_step) step *= max_step / len;
      x[i] += step;
    }
  }
  for (Vec3& p : x) p = box.fold(p);
  return out;
}

Replication run_replication(const Domain& box, double phi, const RelaxParams& params,
                            std::uint64_t seed) {
  Replication r;
  r.seeding = {.r_h_um = params.r_h_um, .phi = phi, .box = box, .seed = seed, .x = {}};
  r.seeding.x = seed_uniform(box, particle_count(phi, box.volume_um3(), params.r_h_um), seed);
  r.relax = relax(box, r.seeding.x, params);
  r.overlap = measure_overlap(box, r.seeding.x, params.r_h_um);
  return r;
}

}  // namespace cytosol::particles
