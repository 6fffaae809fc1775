#pragma once
// A case: a JSON scene with the paper's numbers and tolerances (docs/cases.md).
#include <optional>
#include <string>
#include <vector>

#include "harness/protocol.hpp"
#include "harness/reference.hpp"
#include "harness/schema.hpp"

namespace cytosol::harness {

struct Check {
  std::string name;
  std::string measure;
  json at = json::object();  // the point's parameters it applies to
  std::string reference;     // an entry of reference/*.json
  std::optional<double> rel, abs, n_sigma;
  std::optional<std::pair<double, double>> bounds;  // from the check or the reference
  std::string why;
  std::string xfail;    // non-empty: a known miss, with its cause
  std::string finding;  // "<file>.md#<anchor>" in docs/findings/
  std::string proxy;    // non-empty: the point is not the paper's experiment, and how it differs
  std::string variant;  // non-empty: the model setting, not the paper's, that the point needs
  // The measure's value with the physics under test absent (the bare fluid's viscosity, v_inf
  // without walls, the relaxed cell's diameter): a window that holds it tests nothing.
  std::optional<double> null;
  std::string no_null;  // why no such value exists (a health check, an invariance)
  // A tolerance on the effect itself, relative to r - null: turned into abs by the parser.
  std::optional<double> rel_effect;
  // A parameter the matching points differ in only (the seedings: `seed`): the check judges
  // their mean, with its standard error.
  std::string over;
  // An ordering check: over the matching points sorted by `along`, the measure
  // must rise ("increasing") or fall ("decreasing") strictly.
  std::string along, order;
};

// A parameter chosen so that a measure lands on a paper number: a check against that number, at
// the points the choice applies to, reproduces nothing and reports CALIBRATED, never PASS.
struct Calibration {
  std::string key;                      // the assumed entry's key
  std::vector<std::string> references;  // the entries it was chosen from
  json at = json::object();             // the points that carry the chosen value
};

struct Case {
  std::string path;
  std::string name, title, source, notes;
  const ProtocolSpec* protocol = nullptr;
  std::vector<std::string> effects;
  json parameters = json::object();
  json sweep = json::object();
  json points = json::array();
  json tiers = json::object();
  json assumed = json::array();
  std::vector<Calibration> calibrations;
  std::vector<Check> checks;
};

// Top-level keys of a case file, for the parser and the docs.
struct TopKey {
  std::string key, type, doc;
  bool required;
};
const std::vector<TopKey>& case_keys();
const std::vector<TopKey>& check_keys();

// The tiers a case may define: quick (ctest), nightly (ci/nightly), full (the whole study).
const std::vector<std::string>& tier_names();
bool is_tier(const std::string& name);
std::string tier_list();  // "quick, nightly or full", for messages

// Parses and validates; throws CaseError naming the file, the key and what was expected.
Case load_case(const std::string& path, const References& refs);
Case parse_case(const json& doc, const std::string& path, const References& refs);

// The parameter points a tier runs, each fully resolved (defaults, case, tier,
// sweep, then `overrides`) and validated.
std::vector<json> resolve_points(const Case& c, const std::string& tier, const json& overrides);

// "unknown parameter of protocol P", and for a key in the retired `_fg` spelling the key that
// replaced it (the mass unit 1e-15 kg is a picogram).
std::string unknown_parameter(const ProtocolSpec& p, const std::string& key);

// The half-width of a check's window about `reference` as the case states it: abs + rel |reference|
// (a rel_effect is stored as its abs); n_sigma's scatter is the run's to add.
double stated_tolerance(const Check& k, double reference);

// The values a check passes for, as far as the case alone fixes them (bounds, a reference with
// rel or abs, their intersection; n_sigma may widen it in the run); none for an ordering or a
// check on the scatter alone.
std::optional<std::pair<double, double>> static_window(const Check& k, const References& refs);

// True when every key of `at` has the same value in `point`.
bool point_matches(const json& point, const json& at);

}  // namespace cytosol::harness
