#include "solver/scene/scene.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "solver/scene/warnings.hpp"

namespace cytosol {
namespace {
using Clock = std::chrono::steady_clock;
// Forking threads costs more than moving a few thousand points.
constexpr std::ptrdiff_t kParallelFrom = 4096;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

Scene::TimeStepBound Scene::dt_bound() const {
  TimeStepBound b{std::numeric_limits<double>::infinity(), {}};
  for (const auto& e : effects_)
    if (const double bound = e->dt_bound_us(world); bound < b.dt_us)
      b = {bound, std::string(e->name())};
  return b;
}

std::vector<std::string> Scene::check_time_step() const {
  if (const TimeStepBound b = dt_bound(); world.dt_us >= b.dt_us) {
    std::ostringstream msg;
    msg << b.effect << ": dt_us = " << world.dt_us << " is not below this effect's stability bound "
        << b.dt_us << " us";
    throw std::invalid_argument(msg.str());
  }
  time_step_checked_ = true;
  std::vector<std::string> warnings;
  for (const auto& e : effects_) {
    std::string w = e->warning(world);
    if (w.empty()) continue;
    warn(std::string(e->name()) + ": " + w);
    warnings.push_back(std::move(w));
  }
  return warnings;
}

void Scene::integrate_half_kick() {
  const double h = 0.5 * world.dt_us;
  for (auto& set : world.points) {
    const double c = h / set.mass_pg;
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static) if (n >= kParallelFrom)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      if (!set.is_fixed(static_cast<std::size_t>(i))) set.v[i] += c * set.f[i];
  }
}

void Scene::integrate_drift() {
  const double dt = world.dt_us;
  for (auto& set : world.points) {
    const auto n = static_cast<std::ptrdiff_t>(set.size());
#pragma omp parallel for schedule(static) if (n >= kParallelFrom)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (!set.is_fixed(static_cast<std::size_t>(i))) set.x[i] += dt * set.v[i];
      set.f[i].setZero();
    }
  }
}

void Scene::observe_with(SceneObserver* o) {
  observer_ = o;
  observed_step_ = o ? o->next_step(*this) : SceneObserver::kNever;
}

void Scene::step() {
  if (!time_step_checked_ && !step_past_bound) check_time_step();
  // Each effect's share of the forces is kept only for a step the observer looks at.
  std::optional<ForceShares> shares;
  if (world.step + 1 >= observed_step_)
    shares.emplace();  // >=: a loaded checkpoint may jump past it
  auto t0 = Clock::now();
  integrate_half_kick();
  integrate_drift();
  cost_s_["integrate"] += seconds_since(t0);
  for (auto& e : effects_) {
    if (shares) shares->before(world);
    t0 = Clock::now();
    e->add_forces(world);
    cost_s_[std::string(e->name())] += seconds_since(t0);
    if (shares) shares->after(std::string(e->name()), world);
  }
  t0 = Clock::now();
  integrate_half_kick();
  cost_s_["integrate"] += seconds_since(t0);
  for (auto& e : effects_) {
    t0 = Clock::now();
    e->advance(world);
    cost_s_[std::string(e->name())] += seconds_since(t0);
  }
  ++world.step;
  if (shares) {
    shares->step = world.step;
    observer_->observe(*this, std::move(*shares));
    observed_step_ = observer_->next_step(*this);
  }
}

// The likely cause an explicit integrator can name: the time step against the effect's
// bound for the state it ran away to (which may have tightened since the build).
std::string Scene::time_step_hint(const Effect& e) const {
  double bound = 0;
  try {
    bound = e.dt_bound_us(world);
  } catch (const std::exception&) {
    return {};
  }
  if (!std::isfinite(bound)) return {};
  std::ostringstream msg;
  msg << "; dt_us = " << world.dt_us << " against this effect's stability bound " << bound
      << " us for the present state";
  if (world.dt_us >= bound) msg << ": the time step is too large";
  return msg.str();
}

void Scene::check_health() const {
  std::ostringstream msg;
  bool first = true;
  for (const auto& e : effects_) {
    const std::string why = e->health(world);
    if (why.empty()) continue;
    const std::string prefix = std::string(e->name()) + ":";
    const std::string named =
        why.rfind(prefix, 0) == 0 ? why : prefix + " " + why;  // effects may name themselves
    if (!first) {
      // What the other effects saw at the same step tells a cause from its consequences.
      msg << "; also " << named;
      continue;
    }
    first = false;
    msg << named << " at step " << world.step;
    if (const std::string cause = e->likely_cause(world); !cause.empty())
      msg << "; likely cause: " << cause;
    msg << time_step_hint(*e);
    try {
      // Another effect's bound may have tightened past dt since the build (DPs crowding).
      if (const TimeStepBound b = dt_bound(); b.effect != e->name() && std::isfinite(b.dt_us))
        msg << "; the tightest bound now: " << b.effect << " " << b.dt_us << " us";
    } catch (const std::exception&) {
    }
  }
  if (!first) throw Unstable(msg.str());
  for (const auto& set : world.points)
    for (std::size_t i = 0; i < set.size(); ++i)
      if (!set.x[i].allFinite() || !set.v[i].allFinite()) {
        std::ostringstream msg;
        msg << set.name << ": non-finite position or velocity of point " << i << " at step "
            << world.step;
        throw Unstable(msg.str());
      }
}

void Scene::run(std::int64_t n) {
  for (std::int64_t i = 0; i < n; ++i) {
    step();
    if (watch_every <= 0 || world.step % watch_every != 0) continue;
    try {
      check_health();
    } catch (const Unstable& e) {
      if (!observer_) throw;
      throw Unstable(e.what() + observer_->unstable(*this));
    }
  }
}

std::vector<std::string> Scene::effect_names() const {
  std::vector<std::string> names;
  for (const auto& e : effects_) names.emplace_back(e->name());
  return names;
}

}  // namespace cytosol
