#include <gtest/gtest.h>

#include "solver/scene/scene.hpp"

using namespace cytosol;

namespace {
// A constant force on every point, and a spring to the origin: two shares to tell apart.
class Push final : public Effect {
 public:
  std::string_view name() const override { return "push"; }
  void add_forces(World& w) override {
    for (auto& set : w.points)
      for (auto& f : set.f) f += Vec3(0.5, 0, 0);
  }
};
class Spring final : public Effect {
 public:
  std::string_view name() const override { return "spring"; }
  void add_forces(World& w) override {
    for (auto& set : w.points)
      for (std::size_t i = 0; i < set.size(); ++i) set.f[i] -= set.x[i];
  }
  // Runs away past |x| = 3: the watchdog's stop.
  std::string health(const World& w) const override {
    return w.points[0].x[0].norm() > 3 ? "amplitude" : "";
  }
};

Scene two_effects() {
  Scene s;
  s.world.dt_us = 0.01;
  PointSet p;
  p.x = {Vec3(1, 0, 0), Vec3(0, 2, 0)};
  p.resize(2);
  s.world.points.push_back(p);
  s.add(std::make_unique<Push>());
  s.add(std::make_unique<Spring>());
  s.watch_every = 10;
  return s;
}

// Looks after every `every` steps; keeps what it saw.
struct Recorder final : SceneObserver {
  std::int64_t every = 7;
  std::vector<ForceShares> seen;
  std::vector<std::vector<Vec3>> totals;
  int unstable_calls = 0;
  std::int64_t next_step(const Scene& s) const override {
    return (s.world.step / every + 1) * every;
  }
  void observe(const Scene& s, ForceShares shares) override {
    seen.push_back(std::move(shares));
    totals.push_back(s.world.points[0].f);
  }
  std::string unstable(const Scene&) override { return ++unstable_calls, "; picture.pvd"; }
};
}  // namespace

TEST(SceneObserver, SeesTheStepsItNamesWithEachEffectsShare) {
  Scene s = two_effects();
  Recorder r;
  s.observe_with(&r);
  s.run(30);
  ASSERT_EQ(r.seen.size(), 4u);  // steps 7, 14, 21, 28
  for (std::size_t k = 0; k < r.seen.size(); ++k) {
    const ForceShares& f = r.seen[k];
    EXPECT_EQ(f.step, std::int64_t(7 * (k + 1)));
    ASSERT_EQ(f.shares.size(), 2u);
    EXPECT_EQ(f.shares[0].effect, "push");
    EXPECT_EQ(f.shares[1].effect, "spring");
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_NEAR((f.shares[0].by_set[0][i] - Vec3(0.5, 0, 0)).norm(), 0.0, 1e-15);
      // The shares add up to the step's force.
      EXPECT_NEAR((f.shares[0].by_set[0][i] + f.shares[1].by_set[0][i] - r.totals[k][i]).norm(),
                  0.0, 1e-15);
    }
  }
}

TEST(SceneObserver, LooksWithoutChangingTheRun) {
  Scene watched = two_effects(), alone = two_effects();
  Recorder r;
  watched.observe_with(&r);
  watched.run(50);
  alone.run(50);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(watched.world.points[0].x[i], alone.world.points[0].x[i]);
    EXPECT_EQ(watched.world.points[0].v[i], alone.world.points[0].v[i]);
  }
}

TEST(SceneObserver, NamesItsLastPictureInTheWatchdogsMessage) {
  Scene s = two_effects();
  s.world.points[0].v[0] = Vec3(100, 0, 0);  // runs past |x| = 3 within the first watch
  Recorder r;
  s.observe_with(&r);
  try {
    s.run(100);
    FAIL() << "expected Unstable";
  } catch (const Unstable& e) {
    EXPECT_NE(std::string(e.what()).find("spring: amplitude at step 10; picture.pvd"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(r.unstable_calls, 1);
}
