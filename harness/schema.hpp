#pragma once
// The case format's keys: type, unit, range, default and meaning, in one place.
// The parser validates against these specs and `cytosol schema` prints them as
// docs/cases.md, so the documentation and the parser cannot drift apart.
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cytosol::harness {

using json = nlohmann::json;

// Bad input: names the file, the key and what was expected. Exit status 2.
struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Kind { number, integer, boolean, string, choice };

struct KeySpec {
  std::string key;
  Kind kind = Kind::number;
  std::string unit;    // "" for dimensionless or not a quantity
  json default_value;  // null: the key is required
  std::string doc;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;  // for Kind::choice

  // "a number in (0.5, 3]", "one of bgk, trt", ...
  std::string expected() const;
  // Throws CaseError("<where>: expected ..., got ...") when v does not fit.
  void validate(const json& v, const std::string& where) const;
};

// Convenience constructors that read like the physics.
KeySpec number(std::string key, std::string unit, json def, std::string doc, double min = -1e300,
               double max = 1e300, bool min_exclusive = false);
KeySpec positive(std::string key, std::string unit, json def, std::string doc, double max = 1e300);
KeySpec integer(std::string key, json def, std::string doc, double min, double max);
KeySpec choice(std::string key, std::vector<std::string> choices, json def, std::string doc);
KeySpec flag(std::string key, bool def, std::string doc);
KeySpec text(std::string key, std::string def, std::string doc);

const KeySpec* find_key(const std::vector<KeySpec>& specs, const std::string& key);

}  // namespace cytosol::harness
