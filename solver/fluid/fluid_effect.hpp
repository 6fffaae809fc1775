#pragma once
// The fluid as an effect of the scene: it owns the lattice and advances it in
// stage 4 of the step, after every force of the step has been spread onto it.
#include <memory>

#include "solver/fluid/fluid.hpp"
#include "solver/scene/effect.hpp"

namespace cytosol {

class FluidEffect final : public Effect {
 public:
  explicit FluidEffect(std::unique_ptr<Fluid> fluid) : fluid_(std::move(fluid)) {}
  std::string_view name() const override { return "fluid"; }
  void advance(World&) override { fluid_->step(); }
  std::string health(const World&) const override { return fluid_->health(); }
  Fluid& fluid() { return *fluid_; }
  const Fluid& fluid() const { return *fluid_; }

 private:
  std::unique_ptr<Fluid> fluid_;
};

}  // namespace cytosol
