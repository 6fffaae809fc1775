#include <gtest/gtest.h>

#include <cmath>

#include "solver/scene/scene.hpp"

using namespace cytosol;

namespace {
// A linear spring to the origin on every point: k x. Velocity Verlet must keep
// its energy bounded and hit the analytic period.
class Spring final : public Effect {
 public:
  explicit Spring(double k) : k_(k) {}
  std::string_view name() const override { return "spring"; }
  void add_forces(World& w) override {
    for (auto& set : w.points)
      for (std::size_t i = 0; i < set.size(); ++i) set.f[i] -= k_ * set.x[i];
  }
  double dt_bound_us(const World& w) const override {
    return 2.0 * std::sqrt(w.points[0].mass_pg / k_);
  }
  std::string health(const World& w) const override {
    return w.points[0].x[0].norm() > 10 ? "amplitude " + std::to_string(w.points[0].x[0].norm())
                                        : "";
  }

 private:
  double k_;
};

Scene one_point(double k, double dt) {
  Scene s;
  s.world.dt_us = dt;
  PointSet p;
  p.name = "p";
  p.x = {Vec3(1, 0, 0)};
  p.resize(1);
  s.world.points.push_back(p);
  s.add(std::make_unique<Spring>(k));
  return s;
}
}  // namespace

TEST(Scene, VelocityVerletFollowsTheHarmonicOscillator) {
  Scene s = one_point(1.0, 0.01);
  const double period = 2 * M_PI;
  s.run(static_cast<std::int64_t>(std::round(period / 0.01)));
  EXPECT_NEAR(s.world.points[0].x[0].x(), 1.0, 1e-3);
  EXPECT_GT(s.cost_by_effect_s().count("spring"), 0u);
}

TEST(Scene, FixedPointsDoNotMove) {
  Scene s = one_point(1.0, 0.01);
  s.world.points[0].fixed = {1};
  s.run(100);
  EXPECT_EQ(s.world.points[0].x[0], Vec3(1, 0, 0));
}

TEST(Scene, RefusesATimeStepPastAnEffectsBound) {
  Scene s = one_point(1.0, 2.5);  // bound 2 sqrt(m / k) = 2
  try {
    s.check_time_step();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spring"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2"), std::string::npos) << e.what();
  }
}

// The watchdog's message for a scene run until it stops (empty if it never does).
std::string watchdog_message(Scene& s) {
  s.watch_every = 1;
  try {
    s.run(100);
  } catch (const Unstable& e) {
    return e.what();
  }
  return {};
}

TEST(Scene, DoesNotStepPastAnEffectsBound) {
  Scene s = one_point(1.0, 2.5);  // bound 2: the first step checks it
  EXPECT_THROW(s.run(1), std::invalid_argument);
  EXPECT_EQ(s.world.step, 0);
  EXPECT_EQ(s.world.points[0].x[0], Vec3(1, 0, 0));
}

TEST(Scene, WatchdogNamesTheEffectAndTheStep) {
  Scene s = one_point(1.0, 1.5);  // two springs: bound 2 sqrt(m / 2k) = 1.41 no single one has
  s.add(std::make_unique<Spring>(1.0));
  const std::string m = watchdog_message(s);
  EXPECT_EQ(m.rfind("spring: amplitude", 0), 0u) << m;
  EXPECT_NE(m.find("at step"), std::string::npos) << m;
}

TEST(Scene, WatchdogAlsoSaysWhatTheOtherEffectsSawAtThatStep) {
  Scene s = one_point(1.0, 1.5);  // two springs: bound 2 sqrt(m / 2k) = 1.41, unstable
  s.add(std::make_unique<Spring>(1.0));
  const std::string m = watchdog_message(s);
  EXPECT_EQ(m.rfind("spring: amplitude", 0), 0u) << m;
  const auto also = m.find("; also spring: amplitude");
  ASSERT_NE(also, std::string::npos) << m;
  EXPECT_LT(m.find(" at step "), also) << "the step belongs to the first report: " << m;
}
