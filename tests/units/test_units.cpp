#include <gtest/gtest.h>

#include <stdexcept>

#include "solver/units/units.hpp"

using cytosol::LatticeUnits;

TEST(Units, PaperFluidGivesTau068) {
  const LatticeUnits u(1.0, 0.05, 1.0);
  EXPECT_NEAR(u.nu_lattice(1.2), 0.06, 1e-15);
  EXPECT_NEAR(u.tau(1.2), 0.68, 1e-15);
  EXPECT_NEAR(u.viscosity_mPas(u.tau(1.2)), 1.2, 1e-13);
}

TEST(Units, ForceAndVelocityRoundTrip) {
  const LatticeUnits u(0.5, 0.02, 1.3);
  EXPECT_NEAR(u.force_from_lattice(u.force_to_lattice(0.4)), 0.4, 1e-15);
  EXPECT_NEAR(u.velocity_from_lattice(u.velocity_to_lattice(5.894e-3)), 5.894e-3, 1e-18);
  // A node's momentum change F dt in lattice units equals the physical one.
  const double F = 0.4;
  EXPECT_NEAR(u.force_to_lattice(F) * u.mass_pg() * u.agrid_um / u.dt_us, F * u.dt_us, 1e-15);
}

TEST(Units, RejectsImpossibleValues) {
  EXPECT_THROW(LatticeUnits(0.0, 0.05, 1.0), std::invalid_argument);
  EXPECT_THROW(LatticeUnits(1.0, -1.0, 1.0), std::invalid_argument);
  const LatticeUnits u(1.0, 0.05, 1.0);
  EXPECT_THROW(u.tau(0.0), std::invalid_argument);
  EXPECT_THROW(u.tau(-1.0), std::invalid_argument);
}
