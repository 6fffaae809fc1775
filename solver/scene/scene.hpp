#pragma once
// A Scene is the set of effects a case asks for, and the one step loop.
//
// Step order (written once, here; ESPResSo's velocity-Verlet order):
//   1. points: v += dt f / 2m, x += dt v            (f of the previous step)
//   2. points: f = 0; every effect adds its forces  (membrane, particles,
//      confinement, external, coupling: the coupling reads the fluid velocity
//      of the previous step and spreads its reaction onto the fluid)
//   3. points: v += dt f / 2m
//   4. every effect advances its own state          (fluid collide-stream with
//      the forces just spread)
#include <iosfwd>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/scene/effect.hpp"
#include "solver/scene/scene_observer.hpp"
#include "solver/scene/world.hpp"

namespace cytosol {

// A run that went unstable: which effect, what ran away, at which step.
struct Unstable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Scene {
 public:
  World world;

  // Takes ownership; returns a reference for the caller to keep.
  template <class E>
  E& add(std::unique_ptr<E> effect) {
    E& ref = *effect;
    effects_.push_back(std::move(effect));
    time_step_checked_ = false;
    return ref;
  }

  // Refuses a time step at or past any effect's stability bound (the explicit bounds are
  // strict: at the bound an oscillation no longer decays), throwing std::invalid_argument
  // with the bound; logs and returns the effects' build-time warnings (Effect::warning).
  // The first step after the last add() calls it: a scene does not step past a bound unless
  // told to (a test of what the watchdog does there).
  std::vector<std::string> check_time_step() const;
  bool step_past_bound = false;
  // The tightest stability bound over the effects (infinite when none has one) and its effect.
  struct TimeStepBound {
    double dt_us;
    std::string effect;
  };
  TimeStepBound dt_bound() const;
  // Advances n steps; checks health every `watch_every` steps and throws Unstable (after
  // the observer, if any, took its last picture and named it in the message).
  void run(std::int64_t n);
  void step();
  // The watchdog: non-finite or runaway state in any effect or point set.
  void check_health() const;

  // Checkpoint (solver/scene/scene_state.cpp): the step, every point set's x, v, f and
  // every effect's own state, bit-exact on the same machine. load_state needs a scene
  // built the same way and throws std::runtime_error naming what does not match.
  void save_state(std::ostream& out) const;
  void load_state(std::istream& in);

  std::vector<std::string> effect_names() const;
  // The effects of type E, in the order added: what an observer reads.
  template <class E>
  std::vector<const E*> effects_of() const {
    std::vector<const E*> out;
    for (const auto& e : effects_)
      if (const auto* typed = dynamic_cast<const E*>(e.get())) out.push_back(typed);
    return out;
  }
  // Calls `o` after the steps it names (null: none); it must outlive the scene's run.
  void observe_with(SceneObserver* o);
  // Wall time spent in each effect (plus "integrate"), seconds, recorded by step().
  const std::map<std::string, double>& cost_by_effect_s() const { return cost_s_; }
  std::int64_t watch_every = 100;

 private:
  std::string time_step_hint(const Effect& e) const;
  void integrate_half_kick();
  void integrate_drift();
  std::vector<std::unique_ptr<Effect>> effects_;
  std::map<std::string, double> cost_s_;
  mutable bool time_step_checked_ = false;
  SceneObserver* observer_ = nullptr;
  std::int64_t observed_step_ = SceneObserver::kNever;  // the observer's next step, cached
};

}  // namespace cytosol
