#include "solver/units/units.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cytosol {
namespace {
void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << what << " must be a positive finite number, got " << value;
    throw std::invalid_argument(msg.str());
  }
}
}  // namespace

LatticeUnits::LatticeUnits(double agrid, double dt, double rho)
    : agrid_um(agrid), dt_us(dt), rho_pg_um3(rho) {
  require_positive(agrid_um, "grid_um");
  require_positive(dt_us, "dt_us");
  require_positive(rho_pg_um3, "density_pg_um3");
}

double LatticeUnits::nu_lattice(double eta_mPas) const {
  require_positive(eta_mPas, "viscosity_mPas");
  return (eta_mPas / rho_pg_um3) * dt_us / (agrid_um * agrid_um);
}

double LatticeUnits::tau(double eta_mPas) const {
  const double t = 3.0 * nu_lattice(eta_mPas) + 0.5;
  if (!(t > 0.5)) {
    std::ostringstream msg;
    msg << "relaxation time tau = " << t << " must exceed 0.5 (viscosity_mPas = " << eta_mPas
        << ", dt_us = " << dt_us << ", grid_um = " << agrid_um << ")";
    throw std::invalid_argument(msg.str());
  }
  return t;
}

double LatticeUnits::viscosity_mPas(double tau) const {
  return (tau - 0.5) / 3.0 * agrid_um * agrid_um / dt_us * rho_pg_um3;
}

}  // namespace cytosol
