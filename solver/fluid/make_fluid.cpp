// The factory: checks the parameters, then picks the storage precision.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solver/fluid/lb_fluid.hpp"

namespace cytosol {
namespace {

void reject(const std::string& what) { throw std::invalid_argument("fluid: " + what); }

void check(const FluidParams& p) {
  for (int a = 0; a < 3; ++a)
    if (p.n[a] <= 0)
      reject("n[" + std::to_string(a) + "] = " + std::to_string(p.n[a]) +
             " nodes, expected a positive size");
  if (!(p.tau > 0.5) || !std::isfinite(p.tau)) {
    std::ostringstream msg;
    msg << "tau = " << p.tau << ", expected tau > 0.5 (viscosity nu = (tau - 1/2)/3 > 0)";
    reject(msg.str());
  }
  if (!(p.magic > 0) || !std::isfinite(p.magic)) {
    std::ostringstream msg;
    msg << "magic = " << p.magic << ", expected a positive TRT magic parameter (3/16 default)";
    reject(msg.str());
  }
  for (int a = 0; a < 3; ++a) {
    const WallPlanes& w = p.walls[a];
    if (!w.present) continue;
    for (const Vec3* u : {&w.u_low, &w.u_high})
      if (!u->allFinite() || (*u)[a] != 0.0) {
        std::ostringstream msg;
        msg << "wall velocity (" << u->transpose() << ") on axis " << a
            << " must be finite and in the wall's plane (component " << a << " zero)";
        reject(msg.str());
      }
  }
}

}  // namespace

std::unique_ptr<Fluid> make_fluid(const FluidParams& p) {
  check(p);
  if (p.precision == Precision::f32) return std::make_unique<LbFluid<float>>(p);
  return std::make_unique<LbFluid<double>>(p);
}

}  // namespace cytosol
