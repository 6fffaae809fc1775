#pragma once
// Two templates that keep a case a scene: a case may `extend` another (a variant of a scene
// names only what it changes), and a check may range `for_each` value of a table's rows (one
// entry for Table A6, not forty). Both are expanded before the case is validated, so every
// expanded check and every inherited point is checked as if it were written out.
#include <string>
#include <vector>

#include "harness/schema.hpp"

namespace cytosol::harness {

// The case `doc` with its `extend` resolved: the base case (the file `<extend>.json` beside
// `path`, itself possibly extending another) supplies protocol, effects, parameters, sweep,
// points, tiers and assumed; the derived case's parameters are laid over the base's key by
// key, its other keys replace the base's whole. case, title, source, notes and checks are
// never inherited. Throws CaseError naming the file and key.
json resolve_extend(const json& doc, const std::string& path);

// One check entry per combination of its `for_each` values (the cartesian product; a value is
// a list, or "sweep" for the case's own sweep list of that parameter). A parameter key is set
// in the check's `at`; the key `measure` sets the measure. `{key}` in name and reference is
// replaced by the value as JSON writes it (0.016, "d_a_um" without quotes). A check without
// for_each is returned as it is.
std::vector<json> expand_for_each(const json& check, const json& sweep, const std::string& path,
                                  const std::string& at);

}  // namespace cytosol::harness
