#include "harness/protocols/cytosol_setup.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "harness/protocols/dp_setup.hpp"
#include "solver/confinement/cell_seeding.hpp"
#include "solver/particles/measures.hpp"

namespace cytosol::harness {

particles::Seeding cell_seeding(const Params& p, const Mesh& mesh, particles::Overlap& overlap) {
  const double phi = p.num("phi");
  particles::Seeding s = saved_or_seeded(p, inner_confinement(p).c_star_um, [&] {
    auto cs = confinement::seed_in_cell(mesh, phi, cell_seeding_params(p),
                                        static_cast<std::uint64_t>(p.integer("seed")));
    if (cs.leaks > 0)
      throw BadInput("the seeding left " + std::to_string(cs.leaks) +
                     " DPs outside the cell (phi " + std::to_string(phi) +
                     " is too dense for this mesh)");
    return cs.seeding;
  });
  overlap = particles::measure_overlap(s.box, s.x, p.num("r_h_um"));
  return s;
}

KeySpec c_star_parameter() {
  return positive("c_star_r_h", "r_h", confinement::inner_confinement(1.0).c_star_um,
                  "cutoff c* of the inner DP-membrane repulsion in units of r_h (Table A4: 2); "
                  "the membrane's edge rule bounds it below",
                  100.0);
}

confinement::ConfinementParams inner_confinement(const Params& p) {
  auto inner = confinement::inner_confinement(p.num("r_h_um"));
  inner.c_star_um = p.num("c_star_r_h") * p.num("r_h_um");
  return inner;
}

confinement::CellSeedParams cell_seeding_params(const Params& p) {
  auto params = confinement::paper_cell_seeding(p.num("r_h_um"));
  params.membrane = inner_confinement(p);
  return params;
}

std::vector<KeySpec> cytosol_parameters() {
  // No DPs unless the case asks; when it does, Table 7's first row (phi 0.5, r_h 0.2,
  // gamma_dpd 2.5) and the default DP-fluid friction, which the fluid's nodes can take at
  // the paper's dt: 15 DPs per node at phi 0.5 load a node with 15 x 0.5 pg/us
  // (fluid_side_bound.hpp).
  auto specs = dp_parameters({.phi = 0.0, .r_h_um = 0.2, .gamma_dpd = 2.5});
  specs.push_back(c_star_parameter());
  specs.push_back(seeding_file_parameter());
  return specs;
}

Cytosol add_cytosol(Scene& scene, const Params& p, const Mesh& mesh, const Cell& cell,
                    const Vec3& centre_um) {
  Cytosol c;
  const particles::Seeding seeding = cell_seeding(p, mesh, c.seed);
  c.set = scene.world.points.size();
  scene.world.points.push_back(
      make_dp_set(confinement::place_in_cell(seeding, mesh, centre_um), p));
  auto dp = dp_particles(p);
  dp.wall.reset();  // the membrane confines them
  scene.add(std::make_unique<particles::ParticleEffect>(c.set, dp));
  c.confinement = &scene.add(std::make_unique<confinement::ConfinementEffect>(
      c.set, cell.set, mesh, 1, inner_confinement(p)));
  c.gamma = dp_coupling_gamma(p);
  c.implicit = dp_coupling_implicit(p);
  return c;
}

}  // namespace cytosol::harness
