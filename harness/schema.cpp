#include "harness/schema.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cytosol::harness {
namespace {
std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}
}  // namespace

std::string KeySpec::expected() const {
  switch (kind) {
    case Kind::boolean:
      return "true or false";
    case Kind::string:
      return "a string";
    case Kind::choice:
      return "one of " + join(choices);
    case Kind::number:
    case Kind::integer: {
      std::string what = kind == Kind::integer ? "an integer" : "a number";
      const bool lo = std::isfinite(min) && min > -1e299, hi = std::isfinite(max) && max < 1e299;
      if (!lo && !hi) return what;
      return what + " in " + (lo && !min_exclusive ? "[" : "(") + (lo ? fmt(min) : "-inf") + ", " +
             (hi ? fmt(max) : "inf") + (hi ? "]" : ")") + (unit.empty() ? "" : " " + unit);
    }
  }
  return "";
}

void KeySpec::validate(const json& v, const std::string& where) const {
  bool ok = false;
  switch (kind) {
    case Kind::boolean:
      ok = v.is_boolean();
      break;
    case Kind::string:
      ok = v.is_string();
      break;
    case Kind::choice:
      ok = v.is_string() &&
           std::find(choices.begin(), choices.end(), v.get<std::string>()) != choices.end();
      break;
    case Kind::integer:
    case Kind::number: {
      if (!v.is_number()) break;
      const double x = v.get<double>();
      if (kind == Kind::integer && (!v.is_number_integer() && std::floor(x) != x)) break;
      ok = std::isfinite(x) && (min_exclusive ? x > min : x >= min) && x <= max;
      break;
    }
  }
  if (!ok) throw CaseError(where + ": expected " + expected() + ", got " + v.dump());
}

KeySpec number(std::string key, std::string unit, json def, std::string doc, double min, double max,
               bool min_exclusive) {
  KeySpec s;
  s.key = std::move(key);
  s.unit = std::move(unit);
  s.default_value = std::move(def);
  s.doc = std::move(doc);
  s.min = min;
  s.max = max;
  s.min_exclusive = min_exclusive;
  return s;
}

KeySpec positive(std::string key, std::string unit, json def, std::string doc, double max) {
  return number(std::move(key), std::move(unit), std::move(def), std::move(doc), 0.0, max, true);
}

KeySpec integer(std::string key, json def, std::string doc, double min, double max) {
  KeySpec s = number(std::move(key), "", std::move(def), std::move(doc), min, max);
  s.kind = Kind::integer;
  return s;
}

KeySpec choice(std::string key, std::vector<std::string> choices, json def, std::string doc) {
  KeySpec s;
  s.key = std::move(key);
  s.kind = Kind::choice;
  s.choices = std::move(choices);
  s.default_value = std::move(def);
  s.doc = std::move(doc);
  return s;
}

KeySpec flag(std::string key, bool def, std::string doc) {
  KeySpec s;
  s.key = std::move(key);
  s.kind = Kind::boolean;
  s.default_value = def;
  s.doc = std::move(doc);
  return s;
}

KeySpec text(std::string key, std::string def, std::string doc) {
  KeySpec s;
  s.key = std::move(key);
  s.kind = Kind::string;
  s.default_value = std::move(def);
  s.doc = std::move(doc);
  return s;
}

const KeySpec* find_key(const std::vector<KeySpec>& specs, const std::string& key) {
  for (const auto& s : specs)
    if (s.key == key) return &s;
  return nullptr;
}

}  // namespace cytosol::harness
