// The phi-overlap study of Section 5.3 (Table 3): random seedings of DPs at a
// volume fraction in a small box, relaxed with the conservative forces only;
// the smallest pair distance over the replications and the largest number of
// pairs closer than 2 r_h. Pure particles: no fluid is built.
#include <algorithm>
#include <cmath>
#include <limits>

#include "harness/protocols/cytosol_setup.hpp"
#include "harness/protocols/registry.hpp"
#include "solver/confinement/accessible_volume.hpp"
#include "solver/confinement/cell_overlap.hpp"
#include "solver/core/ball.hpp"
#include "solver/mesh/make_rbc.hpp"
#include "solver/mesh/measures.hpp"
#include "solver/particles/seeding.hpp"

namespace cytosol::harness {
namespace {

// One relaxed seeding: its overlap, its relaxation, its DPs and (in the RBC) those outside.
struct Replication {
  particles::Overlap overlap;
  particles::RelaxResult relax;
  std::size_t n = 0, leaks = 0;
};

// The point's seeding with this seed: in the cube (periodic, or walls on the y and z faces),
// or, given the RBC, in the box inscribed in it and relaxed against its fixed membrane with the
// inner repulsion of Table A4.
Replication replicate(const Params& p, const Mesh& rbc, std::uint64_t seed) {
  const double r_h = p.num("r_h_um"), phi = p.num("phi");
  if (!rbc.nodes.empty()) {
    const auto rep = confinement::overlap_replication(rbc, phi, cell_seeding_params(p), seed);
    return {rep.overlap, rep.cell.relax, rep.cell.seeding.x.size(), rep.cell.leaks};
  }
  Domain box;
  box.length_um = Vec3::Constant(p.num("box_um"));
  const bool walls = p.str("boundaries") == "yz";
  box.periodic = {true, !walls, !walls};
  auto relax = particles::paper_relaxation(r_h);
  // "pair": the DP's own soft sphere on the centre-to-face distance, as an ESPResSo
  // constraint with the suspension's interaction would act; "mirror": walls.hpp.
  if (p.str("wall_model") == "pair") relax.wall = particles::SoftSphere::paper(r_h).params();
  const auto rep = particles::run_replication(box, phi, relax, seed);
  return {rep.overlap, rep.relax, rep.seeding.x.size(), 0};
}

// Table 3's measures over the replications: the closest pair of all, the most pairs of any.
struct Replications {
  double d_min = std::numeric_limits<double>::infinity();
  std::size_t n_pairs_max = 0, converged = 0, n = 0, leaks = 0;
  double iterations = 0;
  std::vector<double> d_min_each, n_pairs_each;

  void add(const Replication& r) {
    d_min = std::min(d_min, r.overlap.d_min_um);
    n_pairs_max = std::max(n_pairs_max, r.overlap.n_pairs);
    converged += r.relax.converged ? 1 : 0;
    iterations += r.relax.iterations;
    n = r.n;
    leaks += r.leaks;
    d_min_each.push_back(r.overlap.d_min_um);
    n_pairs_each.push_back(static_cast<double>(r.overlap.n_pairs));
  }
};

PointOutcome run(const Params& p, Progress& progress) {
  const bool in_rbc = p.str("boundaries") == "rbc";
  if (in_rbc != (p.has_effect("membrane") && p.has_effect("confinement")))
    throw BadInput("boundaries = rbc goes with the effects membrane and confinement, and only it");
  const Mesh rbc = in_rbc ? make_rbc(p.integer("rbc_nodes")) : Mesh{};
  const int reps = p.integer("replications");
  const auto seed0 = static_cast<std::uint64_t>(p.integer("seed"));
  Replications all;
  progress.begin(reps);
  for (int r = 0; r < reps; ++r) {
    all.add(replicate(p, rbc, seed0 + static_cast<std::uint64_t>(r)));
    progress.update(r + 1);
  }
  PointOutcome out;
  out.cost.effects = p.effects();  // no scene: the relaxations
  out.cost.steps = static_cast<std::int64_t>(all.iterations);
  out.measured["d_min_um"] = all.d_min;
  out.measured["n_pairs"] = static_cast<double>(all.n_pairs_max);
  out.measured["n_particles"] = static_cast<double>(all.n);
  out.measured["converged_fraction"] = static_cast<double>(all.converged) / reps;
  out.measured["iterations_mean"] = all.iterations / reps;
  out.measured["leaks"] = static_cast<double>(all.leaks);
  if (in_rbc) {
    const double r_h = p.num("r_h_um");
    const double v_cell = area_and_volume(rbc).volume_um3;
    const double v_free = confinement::accessible_volume_um3(
        rbc.nodes, rbc.triangles, cell_seeding_params(p).membrane.c_star_um,
        confinement::accessible_grid_um(r_h));
    out.measured["accessible_volume_rel"] = v_free / v_cell;
    out.measured["phi_accessible"] = static_cast<double>(all.n) * ball_volume(r_h) / v_free;
  }
  out.series = {{"d_min_um", all.d_min_each}, {"n_pairs", all.n_pairs_each}};
  return out;
}

}  // namespace

ProtocolSpec phi_overlap_protocol() {
  ProtocolSpec s;
  s.name = "phi_overlap";
  s.doc =
      "Random seedings relaxed with conservative forces (Section 5.3, Table 3): d_min over the "
      "replications and the largest number of pairs closer than 2 r_h. No fluid.";
  s.parameters = {
      positive("phi", "", 0.5, "target volume fraction of the DPs", 0.74),
      positive("r_h_um", "um", 0.2, "DP radius (Table 3: 0.2)", 10.0),
      positive("box_um", "um", 2.0, "cube side (Section 5.3: 2 um, the thickness of an RBC)",
               100.0),
      choice("boundaries", {"none", "yz", "rbc"}, "none",
             "periodic cube, walls on the y and z faces, or inside the RBC (box_um unused)"),
      integer("rbc_nodes", 1002, "RBC mesh nodes (Table A2), for boundaries = rbc", 12, 1e7),
      c_star_parameter(),
      choice("wall_model", {"mirror", "pair"}, "mirror",
             "DP-wall force: the pair soft sphere on the centre-wall distance (cutoff 2 r_h), or "
             "its mirror image (cutoff r_h)"),
      integer("replications", 10, "independent random seedings", 1, 1e6),
      integer("seed", 1, "seed of the first replication; replication r uses seed + r", 0, 1e15),
  };
  s.required_effects = {"particles"};
  s.optional_effects = {"membrane", "confinement"};
  s.measures = {
      {"d_min_um", "um", "smallest pair distance over all replications"},
      {"n_pairs", "", "largest number of pairs closer than 2 r_h in any replication"},
      {"n_particles", "", "DPs per seeding, round(phi V / (4/3 pi r_h^3))"},
      {"converged_fraction", "", "fraction of relaxations that met the force tolerance"},
      {"iterations_mean", "", "mean relaxation iterations"},
      {"leaks", "", "DPs outside the cell after relaxation, summed over replications (rbc)"},
      {"accessible_volume_rel", "",
       "the cell's volume a DP centre reaches farther than c* from every node, over the "
       "cell's",
       "boundaries rbc"},
      {"phi_accessible", "",
       "the DPs' volume over the accessible volume: their packing where they can be",
       "boundaries rbc"},
  };
  s.run = run;
  return s;
}

}  // namespace cytosol::harness
