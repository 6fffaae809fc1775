#include "harness/case_templates.hpp"

#include <filesystem>
#include <fstream>

namespace cytosol::harness {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& key, const std::string& what) {
  throw CaseError(path + ": " + key + ": " + what);
}

constexpr int kMaxExtendDepth = 4;

json read_base(const std::string& path, const std::string& base) {
  const std::filesystem::path file = std::filesystem::path(path).parent_path() / (base + ".json");
  std::ifstream in(file);
  if (!in)
    fail(path, "extend", "no case \"" + base + "\" beside it (expected " + file.string() + ")");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    fail(path, "extend", file.string() + " is not valid JSON: " + e.what());
  }
}

json resolve(const json& doc, const std::string& path, int depth) {
  if (!doc.is_object() || !doc.contains("extend")) return doc;
  if (!doc["extend"].is_string())
    fail(path, "extend", "expected the name of a case, got " + doc["extend"].dump());
  if (depth >= kMaxExtendDepth)
    fail(path, "extend", "more than " + std::to_string(kMaxExtendDepth) + " cases deep (a cycle?)");
  const std::string name = doc["extend"].get<std::string>();
  const std::string base_path =
      (std::filesystem::path(path).parent_path() / (name + ".json")).string();
  const json base = resolve(read_base(path, name), base_path, depth + 1);
  json out = json::object();
  for (const char* key :
       {"protocol", "effects", "parameters", "sweep", "points", "tiers", "assumed"})
    if (base.contains(key)) out[key] = base[key];
  for (const auto& [k, v] : doc.items()) {
    if (k == "extend") continue;
    if (k == "parameters" && out.contains("parameters") && v.is_object() && out[k].is_object())
      for (const auto& [p, value] : v.items()) out[k][p] = value;
    else
      out[k] = v;
  }
  return out;
}

std::string as_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string substitute(std::string s, const json& values) {
  for (const auto& [k, v] : values.items()) {
    const std::string pattern = "{" + k + "}";
    for (auto at = s.find(pattern); at != std::string::npos; at = s.find(pattern, at))
      s.replace(at, pattern.size(), as_text(v)), at += as_text(v).size();
  }
  return s;
}

}  // namespace

json resolve_extend(const json& doc, const std::string& path) { return resolve(doc, path, 0); }

std::vector<json> expand_for_each(const json& check, const json& sweep, const std::string& path,
                                  const std::string& at) {
  if (!check.is_object() || !check.contains("for_each")) return {check};
  const json& each = check["for_each"];
  if (!each.is_object() || each.empty())
    fail(path, at + "for_each", "expected an object: key -> list of values (or \"sweep\")");
  std::vector<json> combos = {json::object()};
  for (const auto& [k, v] : each.items()) {
    json values = v;
    if (v == "sweep") {
      if (!sweep.contains(k)) fail(path, at + "for_each." + k, "the case has no sweep over " + k);
      values = sweep[k];
    }
    if (!values.is_array() || values.empty())
      fail(path, at + "for_each." + k, "expected a non-empty list or \"sweep\", got " + v.dump());
    if (k != "measure" && check.contains("at") && check["at"].contains(k))
      fail(path, at + "for_each." + k, "also given in at: name it in one place");
    std::vector<json> next;
    for (const auto& c : combos)
      for (const auto& value : values) {
        json d = c;
        d[k] = value;
        next.push_back(d);
      }
    combos = std::move(next);
  }
  std::vector<json> out;
  for (const auto& values : combos) {
    json c = check;
    c.erase("for_each");
    for (const char* key : {"name", "reference"})
      if (c.contains(key) && c[key].is_string())
        c[key] = substitute(c[key].get<std::string>(), values);
    for (const auto& [k, v] : values.items()) {
      if (k == "measure")
        c["measure"] = v;
      else
        c["at"][k] = v;
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace cytosol::harness
