#include "harness/protocols/dp_setup.hpp"

#include <cstdint>
#include <filesystem>
#include <numbers>

#include "harness/io/seeding_io.hpp"

namespace cytosol::harness {

std::vector<KeySpec> dp_parameters(const DpDefaults& d) {
  return {
      number("phi", "", d.phi, "DP volume fraction; 0: no DPs", 0.0, 0.74),
      positive("r_h_um", "um", d.r_h_um, "DP radius", 10.0),
      number("gamma_dpd", "nN s/m", d.gamma_dpd, "DPD friction, gamma_par = gamma_perp", 0.0, 1e3),
      choice("conservative", {"hat", "soft_sphere", "none"}, "hat",
             "DP-DP repulsion with DPD (Table A3)"),
      choice("conservative_without_dpd", {"hat", "soft_sphere", "none"}, "soft_sphere",
             "DP-DP repulsion when gamma_dpd = 0 (Figure 5: soft sphere)"),
      positive("dp_mass_pg", "pg", 1.0, "DP mass", 1e6),
      choice("dp_coupling_rule", {"stokes", "fixed"}, d.coupling_rule,
             "DP-fluid friction: 6 pi eta r_h, or dp_coupling_pg_us"),
      positive("dp_coupling_pg_us", "nN s/m", d.coupling_pg_us,
               "DP-fluid friction when the rule is fixed", 1e6),
      choice("dp_coupling_exchange", {"explicit", "implicit"}, "explicit",
             "DP-fluid friction exchanged explicitly (bounded by the DPs per node, "
             "solver/coupling/fluid_side_bound.hpp) or implicitly, stable at any friction"),
      integer("seed", 1, "seed of the random seeding", 0, 1e15),
  };
}

PointSet make_dp_set(const std::vector<Vec3>& x_um, const Params& p) {
  PointSet dps;
  dps.name = "dps";
  dps.x = x_um;
  dps.resize(dps.x.size());
  dps.mass_pg = p.num("dp_mass_pg");
  return dps;
}

particles::ParticleParams dp_particles(const Params& p) {
  const double gamma = p.num("gamma_dpd");
  const auto cons = gamma > 0 ? p.str("conservative") : p.str("conservative_without_dpd");
  return particles::paper_particles(p.num("r_h_um"), gamma, cons);
}

namespace {

// What a seeding was made with, as the mismatch message lists it.
std::string provenance(double r_h_um, double phi, std::uint64_t seed, double c_star_um) {
  return "r_h_um = " + std::to_string(r_h_um) + ", phi = " + std::to_string(phi) +
         ", seed = " + std::to_string(seed) + ", c* = " + std::to_string(c_star_um) + " um";
}

}  // namespace

KeySpec seeding_file_parameter() {
  return text("seeding_file", "",
              "relaxed DP seeding read from here if it exists (it must hold the case's r_h_um, "
              "phi, seed and c*), else written; empty: seed every run");
}

particles::Seeding saved_or_seeded(const Params& p, double c_star_um,
                                   const std::function<particles::Seeding()>& seed) {
  const double r_h = p.num("r_h_um"), phi = p.num("phi");
  const auto seed_value = static_cast<std::uint64_t>(p.integer("seed"));
  const std::string file = p.str("seeding_file");
  if (!file.empty() && std::filesystem::exists(file)) {
    particles::Seeding s = read_seeding(file);
    if (s.r_h_um != r_h || s.phi != phi || s.seed != seed_value || s.c_star_um != c_star_um)
      throw BadInput("seeding_file " + file + " was seeded with " +
                     provenance(s.r_h_um, s.phi, s.seed, s.c_star_um) + "; the case asks for " +
                     provenance(r_h, phi, seed_value, c_star_um) + " (delete the file to reseed)");
    return s;
  }
  particles::Seeding s = seed();
  if (!file.empty()) write_seeding(file, s);
  return s;
}

double dp_coupling_gamma(const Params& p) {
  return p.str("dp_coupling_rule") == "stokes"
             ? 6.0 * std::numbers::pi * p.num("viscosity_mPas") * p.num("r_h_um")
             : p.num("dp_coupling_pg_us");
}

bool dp_coupling_implicit(const Params& p) { return p.str("dp_coupling_exchange") == "implicit"; }

}  // namespace cytosol::harness
