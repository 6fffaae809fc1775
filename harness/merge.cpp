#include "harness/merge.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <vector>

#include "harness/io/atomic_file.hpp"
#include "harness/result.hpp"
#include "harness/runner.hpp"

namespace cytosol::harness {
namespace {
namespace fs = std::filesystem;

struct Part {
  std::string file;
  json result;
};

// The results in `dir` that hold some of a tier's points (`cytosol run --only`), by case and
// tier, each group sorted by file name.
std::map<std::pair<std::string, std::string>, std::vector<Part>> parts_in(const std::string& dir) {
  if (!fs::is_directory(dir)) throw CaseError(dir + ": not a folder of results");
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().extension() == ".json") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  std::map<std::pair<std::string, std::string>, std::vector<Part>> groups;
  for (const auto& f : files) {
    json r;
    try {
      std::ifstream in(f);
      r = json::parse(in);
    } catch (const json::exception& e) {
      throw CaseError(f.string() + ": not valid JSON: " + e.what());
    }
    if (!r.is_object() || !r.contains("only")) continue;  // a whole tier's result, a checkpoint
    for (const char* key : {"case", "tier", "commit", "overrides", "points"})
      if (!r.contains(key))
        throw CaseError(f.string() + ": " + key + ": missing from a point result");
    groups[{r["case"].get<std::string>(), r["tier"].get<std::string>()}].push_back({f.string(), r});
  }
  if (groups.empty())
    throw CaseError(dir +
                    ": no point results (files written by cytosol run --only ... --label ...)");
  return groups;
}

// All parts of one merge come from one build and one set of --set overrides.
void expect_same(const std::vector<Part>& parts, const char* key) {
  for (const auto& p : parts)
    if (p.result[key] != parts.front().result[key])
      throw CaseError(p.file + ": " + key + " is " + p.result[key].dump() + ", but " +
                      parts.front().file + " has " + parts.front().result[key].dump() +
                      ": the parts of a merge must agree");
}

// Why no part has `point`: the part that ran it and failed, else none ran it.
std::string why_missing(const json& point, const std::vector<Part>& parts) {
  for (const auto& p : parts)
    if (point_matches(point, p.result["only"]) && p.result.contains("error"))
      return "failed in " + fs::path(p.file).filename().string() + ": " +
             p.result["error"].get<std::string>();
  return "never ran: no result in the folder holds it";
}

int merge_one(const Case& c, const std::string& tier, const std::vector<Part>& parts,
              const References& refs, const std::string& path) {
  expect_same(parts, "commit");
  expect_same(parts, "overrides");
  const json& first = parts.front().result;
  const std::vector<json> points = resolve_points(c, tier, first["overrides"]);
  for (const auto& p : parts)
    for (const auto& done : p.result["points"])
      if (std::find(points.begin(), points.end(), done.at("parameters")) == points.end())
        throw CaseError(p.file + ": point " + done["parameters"].dump() +
                        " is not a point of tier " + tier + " of " + c.path +
                        " (the case changed since it ran?)");
  json merged = json::array(), missing = json::array(), from = json::array();
  for (const auto& p : parts) from.push_back(fs::path(p.file).filename().string());
  for (const auto& point : points) {
    const json* found = nullptr;
    for (const auto& p : parts)
      for (const auto& done : p.result["points"])
        if (!found && done["parameters"] == point) found = &done;
    if (found)
      merged.push_back(*found);
    else
      missing.push_back({{"parameters", point}, {"why", why_missing(point, parts)}});
  }
  json result = result_head(c, tier, first["commit"].get<std::string>(), first["overrides"]);
  result["merged_from"] = from;
  std::string error;
  if (!missing.empty()) {
    result["missing"] = missing;
    error = "merge: " + std::to_string(missing.size()) + " of " + std::to_string(points.size()) +
            " points missing (see \"missing\")";
  }
  const auto checks =
      complete_result(result, c, refs, merged, error, "its point is missing from the merge");
  write_atomically(path, [&](std::ostream& s) { s << result.dump(1) << "\n"; });
  print_checks(c.name, checks);
  for (const auto& m : missing)
    std::printf("  MISSING %s: %s\n", m["parameters"].dump().c_str(),
                m["why"].get<std::string>().c_str());
  std::printf("%s: %s, %zu of %zu points from %zu files -> %s\n", c.name.c_str(),
              result["status"].get<std::string>().c_str(), merged.size(), points.size(),
              parts.size(), path.c_str());
  return exit_code(error.empty() ? overall(checks) : Status::error);
}

}  // namespace

int merge_results(const std::string& dir, const std::string& out, const std::string& cases_dir,
                  const std::string& reference_dir) {
  try {
    const auto groups = parts_in(dir);
    const bool to_file = fs::path(out).extension() == ".json";
    if (to_file && groups.size() > 1)
      throw CaseError("--out " + out + ": " + dir + " holds parts of " +
                      std::to_string(groups.size()) +
                      " cases or tiers; name a folder to merge each into <case>.<tier>.json");
    if (!to_file) fs::create_directories(out);
    const References refs(reference_dir);
    int worst = 0;
    for (const auto& [key, parts] : groups) {
      const auto& [name, tier] = key;
      const Case c = load_case(cases_dir + "/" + name + ".json", refs);
      const std::string path = to_file ? out : out + "/" + name + "." + tier + ".json";
      worst = std::max(worst, merge_one(c, tier, parts, refs, path));
    }
    return worst;
  } catch (const CaseError& e) {
    std::cerr << "cytosol: merge: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cytosol: merge: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace cytosol::harness
