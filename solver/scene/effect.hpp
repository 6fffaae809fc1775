#pragma once
// One physical effect of a scene: a scene holds only the effects its case names. The step loop
// knows effects only through this interface; each owns its state. docs/solver.md, "Adding an
// effect", lists what a new one touches; tests/scene/test_scene.cpp's Spring is the model.
#include <iosfwd>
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
  // Once health() failed: the likely cause, if the effect can name one beyond the time
  // step (which the scene names itself).
  virtual std::string likely_cause(const World&) const { return {}; }
  // Build-time advice the scene logs but runs with (a lattice Mach number above 0.1).
  virtual std::string warning(const World&) const { return {}; }

  // Checkpoint of the state this effect owns beyond the world's point sets (the fluid's
  // populations), not its configuration: a resumed run rebuilds the scene from the case
  // and then loads this. Stateless effects write nothing; caches (neighbour lists) are
  // rebuilt. load_state throws std::runtime_error for a stream it did not write.
  virtual void save_state(std::ostream&) const {}
  virtual void load_state(std::istream&) {}
};

}  // namespace cytosol
