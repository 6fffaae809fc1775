#pragma once
// A protocol is one computational experiment (a viscometer, the tweezers, ...).
// It declares its parameters, the effects it can build and what it measures;
// it runs one parameter point and returns the measurements. One registration
// line per protocol in protocols/registry.cpp.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "harness/point_cost.hpp"
#include "harness/progress.hpp"
#include "harness/schema.hpp"

namespace cytosol::harness {

// The resolved parameters of one point, already validated against the specs.
class Params {
 public:
  Params(json values, std::vector<std::string> effects)
      : values_(std::move(values)), effects_(std::move(effects)) {}
  double num(const std::string& key) const { return values_.at(key).get<double>(); }
  int integer(const std::string& key) const { return values_.at(key).get<int>(); }
  bool flag(const std::string& key) const { return values_.at(key).get<bool>(); }
  std::string str(const std::string& key) const { return values_.at(key).get<std::string>(); }
  bool has_effect(const std::string& e) const;
  const std::vector<std::string>& effects() const { return effects_; }
  const json& values() const { return values_; }

 private:
  json values_;
  std::vector<std::string> effects_;
};

// A measure is declared once, here, and written by run() under its name: the runner refuses
// a point that writes an undeclared measure or leaves out one declared for every point.
struct MeasureSpec {
  MeasureSpec(std::string name, std::string unit, std::string doc, std::string when = {})
      : name(std::move(name)), unit(std::move(unit)), doc(std::move(doc)), when(std::move(when)) {}
  std::string name;
  std::string unit;  // carried into the result's `units`
  std::string doc;
  std::string when;  // "": every point measures it; else the points that do ("with DPs")
};

// What one point of a run produced.
struct PointOutcome {
  json measured = json::object();  // measure name -> value (and "<name>_stderr" where noisy)
  json series = json::object();    // name -> array, for figures
  PointCost cost;                  // every scene the point ran: cost.add(scene)
};

struct ProtocolSpec {
  std::string name;
  std::string doc;
  std::vector<KeySpec> parameters;
  std::vector<std::string> required_effects;
  std::vector<std::string> optional_effects;
  std::vector<MeasureSpec> measures;
  std::function<PointOutcome(const Params&, Progress&)> run;
  // Optional: what the finished points say together (a fit across a sweep), stored as the
  // result's `summary`. Given the result's `points` entries (parameters, measured, ...).
  std::function<json(const json& points)> summarize;
  // Whether run() watches its scene with Progress::snapshots(), so that a run may ask for
  // snapshots (--snapshot-every-us, a tier's "snapshots").
  bool snapshots = false;
};

// The registered protocols (protocols/registry.cpp), in registration order.
const std::deque<ProtocolSpec>& protocols();
const ProtocolSpec* find_protocol(const std::string& name);
// Adds a protocol (a test's); throws std::logic_error for a name already taken or an effect
// that is not registered (harness/effects.hpp).
void register_protocol(ProtocolSpec spec);

// Thrown by a protocol when a parameter combination is impossible (exit 2).
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace cytosol::harness
