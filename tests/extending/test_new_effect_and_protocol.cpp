// What a new effect and a new protocol take (docs/solver.md, "Adding an effect"): the effect is
// one class (here a linear damper, modelled on the Spring of tests/scene/test_scene.cpp), the
// protocol one spec and run function, each entered with one registration line. A case names the
// effect to build it; a case that does not builds no damper and spends no time in one.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "harness/effects.hpp"
#include "harness/protocol.hpp"
#include "harness/runner.hpp"
#include "solver/scene/scene.hpp"
#include "tests/harness/scratch_dir.hpp"

using namespace cytosol;
using namespace cytosol::harness;

namespace {

// The effect: f = -gamma v on every point, stable for dt < 2 m / gamma.
class Damper final : public Effect {
 public:
  static constexpr std::string_view kName = "damper";
  explicit Damper(double gamma) : gamma_(gamma) {}
  std::string_view name() const override { return kName; }
  void add_forces(World& w) override {
    for (auto& set : w.points)
      for (std::size_t i = 0; i < set.size(); ++i) set.f[i] -= gamma_ * set.v[i];
  }
  double dt_bound_us(const World& w) const override { return 2.0 * w.points[0].mass_pg / gamma_; }

 private:
  double gamma_;
};

// The protocol: one free point launched along x, damped where the case names the damper.
PointOutcome coast(const Params& p, Progress&) {
  Scene scene;
  scene.world.dt_us = p.num("dt_us");
  PointSet point;
  point.name = "point";
  point.x = {Vec3::Zero()};
  point.resize(1);
  point.v[0] = Vec3(1, 0, 0);
  scene.world.points.push_back(point);
  if (p.has_effect("damper")) scene.add(std::make_unique<Damper>(p.num("gamma")));
  scene.run(p.integer("steps"));
  PointOutcome out;
  out.measured["velocity_ratio"] = scene.world.points[0].v[0].x();
  out.cost.add(scene);
  return out;
}

ProtocolSpec coast_protocol() {
  ProtocolSpec s;
  s.name = "coast";
  s.doc = "A launched point, damped or not.";
  s.parameters = {positive("dt_us", "us", 0.01, "time step"),
                  positive("gamma", "nN s/m", 0.5, "damper friction"),
                  integer("steps", 100, "steps to run", 1, 1e6)};
  s.optional_effects = {"damper"};
  s.measures = {{"velocity_ratio", "", "v / v0 at the end"}};
  s.run = coast;
  return s;
}

// Protocols that break the rules the runner holds every point to: one writes a measure its
// spec does not declare, one builds the damper whatever the case names.
ProtocolSpec broken(std::string name, std::function<void(PointOutcome&)> spoil) {
  ProtocolSpec s = coast_protocol();
  s.name = std::move(name);
  s.run = [spoil](const Params& p, Progress& progress) {
    PointOutcome out = coast(Params(p.values(), {"damper"}), progress);
    spoil(out);
    return out;
  };
  return s;
}

// The two registration lines (in the code: harness/effects.cpp, harness/protocols/registry.cpp).
const bool registered = [] {
  register_effect({std::string(Damper::kName), "a linear damper on every point (a test's)"});
  register_protocol(coast_protocol());
  register_protocol(
      broken("coast_undeclared", [](PointOutcome& out) { out.measured["speed_um_us"] = 1.0; }));
  register_protocol(broken("coast_unasked", [](PointOutcome&) {}));
  return true;
}();

class NewEffectAndProtocol : public ScratchDir {
 protected:
  // The case's result, run with these effects; `status` the run's exit status.
  json run(const json& effects, const std::string& protocol = "coast", int status = 0) {
    const json c = {{"case", "coast"},        {"title", "a coasting point"},
                    {"source", "none"},       {"protocol", protocol},
                    {"effects", effects},     {"tiers", {{"quick", json::object()}}},
                    {"checks", json::array()}};
    const auto path = dir / "coast.json";
    std::ofstream(path) << c.dump();
    RunOptions o;
    o.out_dir = dir.string();
    o.progress = false;
    EXPECT_EQ(run_case(path.string(), std::string(CYTOSOL_SOURCE_DIR) + "/reference", o), status);
    std::ifstream in(dir / "coast.quick.json");
    return json::parse(in);
  }
};

TEST_F(NewEffectAndProtocol, ACaseNamingTheEffectBuildsItAndTimesIt) {
  ASSERT_TRUE(registered);
  const json r = run({"damper"});
  const json& point = r.at("points").at(0);
  EXPECT_EQ(point.at("effects"), json({"damper"}));
  EXPECT_GT(point.at("cost").at("by_effect_s").at("damper").get<double>(), 0.0);
  // Velocity Verlet with f = -gamma v: close to exp(-gamma t / m) (m = 1 pg, t = 1 us).
  EXPECT_NEAR(point.at("measured").at("velocity_ratio").get<double>(), std::exp(-0.5), 1e-3);
  EXPECT_EQ(r.at("units").at("parameters").at("gamma"), "nN s/m");
}

TEST_F(NewEffectAndProtocol, ACaseWithoutTheEffectBuildsNoneAndSpendsNoTimeInIt) {
  ASSERT_TRUE(registered);
  const json r = run(json::array());
  const json& point = r.at("points").at(0);
  EXPECT_EQ(point.at("effects"), json::array());
  EXPECT_FALSE(point.at("cost").at("by_effect_s").contains("damper"));
  EXPECT_EQ(point.at("measured").at("velocity_ratio").get<double>(), 1.0);
}

TEST_F(NewEffectAndProtocol, APointWithAnUndeclaredMeasureOrAnUnnamedEffectFails) {
  ASSERT_TRUE(registered);
  EXPECT_NE(run({"damper"}, "coast_undeclared", 3)
                .at("error")
                .get<std::string>()
                .find("undeclared speed_um_us"),
            std::string::npos);
  EXPECT_NE(run(json::array(), "coast_unasked", 3)
                .at("error")
                .get<std::string>()
                .find("built the effect damper, which the case does not name"),
            std::string::npos);
}

}  // namespace
