#pragma once
// Shared by the stability suite (issue 8): a hard case either stays bounded, which its
// test asserts, or stops with cytosol::Unstable, whose message must name the effect,
// the quantity, the step and a likely cause.
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "solver/scene/scene.hpp"

namespace cytosol::stability {

// Points at rest at x, with no force yet.
inline PointSet resting_points(std::string name, std::vector<Vec3> x, double mass_pg = 1.0) {
  PointSet s;
  s.name = std::move(name);
  s.mass_pg = mass_pg;
  s.x = std::move(x);
  s.v.assign(s.x.size(), Vec3::Zero());
  s.f.assign(s.x.size(), Vec3::Zero());
  return s;
}

struct Outcome {
  bool unstable = false;
  std::string message;  // the Unstable message, empty when bounded
};

// Runs n steps with the watchdog on every `watch_every`; never lets Unstable escape.
inline Outcome run_guarded(Scene& scene, std::int64_t n, std::int64_t watch_every = 10) {
  scene.watch_every = watch_every;
  try {
    scene.run(n);
    scene.check_health();  // the last partial interval too
  } catch (const Unstable& e) {
    return {true, e.what()};
  }
  return {};
}

// The message a run that stopped must give: "<effect>: <quantity> ... at step N; <cause>".
inline void expect_clear_message(const Outcome& o, std::string_view effect,
                                 std::string_view cause) {
  ASSERT_TRUE(o.unstable);
  EXPECT_EQ(o.message.rfind(std::string(effect) + ":", 0), 0u) << o.message;
  EXPECT_NE(o.message.find(" at step "), std::string::npos) << o.message;
  EXPECT_NE(o.message.find(cause), std::string::npos) << o.message;
}

// For the report: what each hard case did.
inline void record(const std::string& what, const Outcome& o) {
  std::cout << "[hard case] " << what << ": " << (o.unstable ? "stopped: " + o.message : "bounded")
            << "\n";
}

}  // namespace cytosol::stability
