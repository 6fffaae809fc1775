#pragma once
// Simulation units: length 1 um, time 1 us, mass 1 pg = 1e-15 kg. Then force is
// 1 nN, viscosity 1 mPa s, density 1000 kg/m^3, friction 1 nN s/m.
// Points and membranes live in simulation units; the fluid lives in lattice
// units (length agrid, time dt, mass rho agrid^3 so the lattice density is 1).
// Every conversion between the two is here and nowhere else.
#include "solver/core/vec.hpp"

namespace cytosol {

struct LatticeUnits {
  double agrid_um = 1.0;
  double dt_us = 0.05;
  double rho_pg_um3 = 1.0;  // 1000 kg/m^3

  // Throws std::invalid_argument naming the quantity when a value is impossible.
  LatticeUnits(double agrid_um, double dt_us, double rho_pg_um3);

  double mass_pg() const { return rho_pg_um3 * agrid_um * agrid_um * agrid_um; }
  double length_to_lattice(double x_um) const { return x_um / agrid_um; }
  Vec3 position_to_lattice(const Vec3& x_um) const { return x_um / agrid_um; }
  Vec3 position_from_lattice(const Vec3& x_lb) const { return x_lb * agrid_um; }
  double velocity_to_lattice(double u_um_us) const { return u_um_us * dt_us / agrid_um; }
  double velocity_from_lattice(double u_lb) const { return u_lb * agrid_um / dt_us; }
  double force_to_lattice(double f_nN) const {
    return f_nN * dt_us * dt_us / (mass_pg() * agrid_um);
  }
  double force_from_lattice(double f_lb) const {
    return f_lb * mass_pg() * agrid_um / (dt_us * dt_us);
  }
  // A force density (nN/um^3) on a node, to lattice units.
  double force_density_to_lattice(double f_nN_um3) const {
    return force_to_lattice(f_nN_um3 * agrid_um * agrid_um * agrid_um);
  }
  // Kinematic viscosity nu = eta / rho in lattice units.
  double nu_lattice(double eta_mPas) const;
  // BGK relaxation time tau = 3 nu + 1/2 (lattice units). Throws if tau <= 1/2.
  double tau(double eta_mPas) const;
  // Inverse of tau(): the dynamic viscosity a relaxation time gives, mPa s.
  double viscosity_mPas(double tau) const;
};

}  // namespace cytosol
