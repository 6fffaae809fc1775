#pragma once
// Random seeding of DPs at a volume fraction and their relaxation (Section 4, Section 5.3).
//
// Relaxation (the paper does not give its scheme; this choice decides the Table 3 numbers):
// overdamped steepest descent with the conservative forces only (DP-DP and, on bounded
// axes, DP-wall repulsion), x += mu F per iteration with each DP's displacement capped.
// The mobility mu moves a DP that feels one contact force F(0.9 c) by contact_step_rh r_h.
// It stops when every |F| < force_tol_rel F(0.9 c). With the paper's soft sphere (a force
// that jumps to F(c) > 0 at the cutoff) an unjammed suspension ends there, with no pair
// inside 2 r_h and all forces exactly zero. A jammed one never does: its DPs rattle across
// the cutoffs and the pairs closer than 2 r_h level off. So after patience_iterations it
// goes on only while those pairs still fall, by progress_fraction per progress_window
// iterations, and never beyond max_iterations. Near the jamming onset the pairs still fall
// at 20,000 iterations and are gone a few thousand later (a 1002-node RBC at phi 0.485,
// c* 1.8 r_h: 407 pairs at 20,000, none at 26,875).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "solver/core/domain.hpp"
#include "solver/particles/conservative.hpp"
#include "solver/particles/measures.hpp"

namespace cytosol::particles {

// N = round(phi V / (4/3 pi r_h^3)).
std::size_t particle_count(double phi, double volume_um3, double r_h_um);

// n positions uniform in [0, L) on every axis, from std::mt19937_64(seed) with its own
// 53-bit mapping to [0, 1), so the same seed gives the same bits with any standard library.
// Returned in spatial (cell) order.
std::vector<Vec3> seed_uniform(const Domain& box, std::size_t n, std::uint64_t seed);

struct RelaxParams {
  double r_h_um = 0.2;
  Conservative conservative = SoftSphere::paper(0.2);
  std::optional<SoftSphereParams> wall;  // repulsion from the faces of bounded axes
  double contact_step_rh = 0.02;
  double max_step_rh = 0.1;  // the soft sphere is singular at d = 0
  double force_tol_rel = 1e-3;
  int patience_iterations = 20000;
  int progress_window = 10000;
  double progress_fraction = 0.05;
  int max_iterations = 200000;
  double skin_rh = 0.3;
  // Forces beyond the pairs and walls (a confining membrane, solver/confinement/), added to
  // f (point order) at the positions x of every iteration; empty: none.
  std::function<void(std::span<const Vec3> x, std::span<Vec3> f)> extra_forces;
};

// The paper's relaxation for DPs of radius r_h: Table A3 soft sphere, cutoff 2 r_h, and
// mirror-image walls (walls.hpp) on the bounded axes of the box.
RelaxParams paper_relaxation(double r_h_um);

struct RelaxResult {
  int iterations = 0;  // displacement steps taken
  bool converged = false;
  double max_force_nN = 0.0;  // at the end
};

RelaxResult relax(const Domain& box, std::span<Vec3> x, const RelaxParams& params);

// A seeding as a file records it (harness/io/seeding_io.hpp).
struct Seeding {
  double r_h_um = 0.0;
  double phi = 0.0;
  Domain box;
  std::uint64_t seed = 0;
  double c_star_um = 0.0;  // cutoff of the confining membrane's repulsion; 0: no membrane
  std::vector<Vec3> x;
};

// One replication of the phi-overlap study (Table 3): seed, relax, measure.
struct Replication {
  Seeding seeding;
  RelaxResult relax;
  Overlap overlap;
};
Replication run_replication(const Domain& box, double phi, const RelaxParams& params,
                            std::uint64_t seed);

}  // namespace cytosol::particles
