#pragma once
// The fluid as an effect of the scene: it owns the lattice and advances it in
// stage 4 of the step, after every force of the step has been spread onto it.
#include <algorithm>
#include <memory>
#include <string>

#include "solver/fluid/fluid.hpp"
#include "solver/scene/effect.hpp"
#include "solver/scene/warnings.hpp"

namespace cytosol {

class FluidEffect final : public Effect {
 public:
  explicit FluidEffect(std::unique_ptr<Fluid> fluid) : fluid_(std::move(fluid)) {}
  static constexpr std::string_view kName = "fluid";
  std::string_view name() const override { return kName; }
  void advance(World&) override { fluid_->step(); }
  std::string health(const World&) const override { return fluid_->health(); }
  std::string likely_cause(const World&) const override {
    const double tau = fluid_->params().tau;
    return tau < 0.55 ? "tau = " + std::to_string(tau) +
                            " is close to 1/2, where the lattice viscosity vanishes"
                      : "a flow faster than the lattice carries (lower dt_us or the driving)";
  }
  // The velocities the build knows: the walls'.
  std::string warning(const World&) const override {
    double u = 0;
    for (const auto& w : fluid_->params().walls)
      if (w.present) u = std::max({u, w.u_low.norm(), w.u_high.norm()});
    return mach_warning(u, "a moving wall");
  }
  void save_state(std::ostream& out) const override { fluid_->save(out); }
  void load_state(std::istream& in) override { fluid_->load(in); }
  Fluid& fluid() { return *fluid_; }
  const Fluid& fluid() const { return *fluid_; }

 private:
  std::unique_ptr<Fluid> fluid_;
};

}  // namespace cytosol
