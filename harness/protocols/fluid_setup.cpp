#include "harness/protocols/fluid_setup.hpp"

#include <cmath>
#include <sstream>

#include "solver/fluid/fluid_effect.hpp"

namespace cytosol::harness {

std::vector<KeySpec> fluid_parameters() {
  return {
      positive("grid_um", "um", 1.0, "lattice spacing (Table A1: 1 um)", 10.0),
      positive("dt_us", "us", 0.05, "time step (Table A1: 0.05 us)", 10.0),
      positive("viscosity_mPas", "mPa s", 1.2, "dynamic viscosity of the fluid (Table A1: 1.2)",
               1e3),
      positive("density_pg_um3", "pg/um^3", 1.0, "fluid density, 1 = 1000 kg/m^3 (Table A1)", 1e3),
      choice("collision", {"bgk", "trt"}, "trt", "collision operator"),
      positive("magic", "", 3.0 / 16.0, "TRT magic parameter; 3/16 puts bounce-back walls half-way",
               10.0),
      choice("odd_modes", {"magic", "espresso42"}, "magic",
             "how TRT relaxes the odd (kinetic) moments: magic, tau- from the magic parameter; "
             "espresso42, fully each step (tau- = 1, magic (tau - 1/2) / 2), as ESPResSo 4.2's "
             "default lattice does (gamma_odd = 0), the paper's software: its walls' position "
             "and a coupled object's drag then depend on tau (docs/findings/espresso.md)"),
      choice("precision", {"f64", "f32"}, "f64", "storage precision of the populations"),
  };
}

std::vector<KeySpec> concat(std::initializer_list<std::vector<KeySpec>> groups) {
  std::vector<KeySpec> all;
  for (const auto& g : groups) all.insert(all.end(), g.begin(), g.end());
  return all;
}

FluidSetup fluid_setup(const Params& p, const Vec3& size_um, std::array<bool, 3> walls) {
  FluidSetup s{
      LatticeUnits(p.num("grid_um"), p.num("dt_us"), p.num("density_pg_um3")), {}, size_um};
  for (int k = 0; k < 3; ++k) {
    const double cells = size_um[k] / s.units.agrid_um;
    if (std::abs(cells - std::round(cells)) > 1e-9 || std::round(cells) < 1) {
      std::ostringstream m;
      m << "box side " << size_um[k] << " um is not a whole number of grid cells of "
        << s.units.agrid_um << " um";
      throw BadInput(m.str());
    }
    s.params.n[k] = static_cast<int>(std::round(cells));
    s.params.walls[k].present = walls[k];
  }
  s.params.tau = s.units.tau(p.num("viscosity_mPas"));
  s.params.collision = p.str("collision") == "bgk" ? Collision::bgk : Collision::trt;
  s.params.magic = p.num("magic");
  if (p.str("odd_modes") == "espresso42") {
    if (s.params.collision != Collision::trt)
      throw BadInput(
          "odd_modes espresso42 is a TRT setting: collision bgk relaxes every moment with tau");
    s.params.magic = 0.5 * (s.params.tau - 0.5);  // (tau+ - 1/2)(tau- - 1/2) with tau- = 1
  }
  s.params.precision = p.str("precision") == "f32" ? Precision::f32 : Precision::f64;
  return s;
}

void set_box(Scene& scene, const FluidSetup& fs) {
  scene.world.dt_us = fs.units.dt_us;
  scene.world.domain.length_um = fs.box_um;
  for (int k = 0; k < 3; ++k) scene.world.domain.periodic[k] = !fs.params.walls[k].present;
}

Fluid& add_fluid(Scene& scene, const FluidSetup& fs) {
  return scene.add(std::make_unique<FluidEffect>(make_fluid(fs.params))).fluid();
}

}  // namespace cytosol::harness
