#pragma once
// One physical effect of a scene (DESIGN.md, "Only the effects a scene calls for").
// The step loop knows effects only through this interface; each owns its state.
#include <limits>
#include <string>
#include <string_view>

namespace cytosol {

struct World;

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;

  // Stage 2 of a step: add this effect's forces to the points (positions at
  // t + dt, velocities at t + dt/2) and, for couplings, to the fluid.
  virtual void add_forces(World&) {}
  // Stage 4: advance state the effect owns (the fluid's collide-stream).
  virtual void advance(World&) {}
  // Largest time step in us this effect is stable with; checked when the scene is built.
  virtual double dt_bound_us(const World&) const { return std::numeric_limits<double>::infinity(); }
  // Watchdog: empty when healthy, else what ran away and why (named by the scene).
  virtual std::string health(const World&) const { return {}; }
};

}  // namespace cytosol
