#include "harness/result.hpp"

#include <cstdio>
#include <ctime>
#include <set>

namespace cytosol::harness {
namespace {

// The result's date: now, in UTC, ISO 8601.
std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// The totals over the points, from what each point's cost entry records.
json total_cost(const json& points) {
  double wall = 0, updates = 0;
  std::int64_t steps = 0;
  std::map<std::string, double> by_effect;
  for (const auto& point : points) {
    const json& cost = point.at("cost");
    const double w = cost.at("wall_s").get<double>();
    wall += w;
    steps += cost.at("steps").get<std::int64_t>();
    // MLUPS times wall time: the node updates the point's cost records.
    if (!cost.at("mlups").is_null()) updates += cost.at("mlups").get<double>() * 1e6 * w;
    for (const auto& [k, v] : cost.at("by_effect_s").items()) by_effect[k] += v.get<double>();
  }
  return cost_json(wall, steps, updates, by_effect);
}

// Each parameter's and measure's unit ("" where it has none), as the protocol declares it.
json units_of(const ProtocolSpec& p) {
  json u = {{"parameters", json::object()}, {"measures", json::object()}};
  for (const auto& k : p.parameters) u["parameters"][k.key] = k.unit;
  for (const auto& m : p.measures) u["measures"][m.name] = m.unit;
  return u;
}

}  // namespace

json cost_json(double wall_s, std::int64_t steps, double node_updates,
               const std::map<std::string, double>& by_effect) {
  json j = {{"wall_s", wall_s}, {"steps", steps}, {"by_effect_s", by_effect}};
  j["mlups"] = node_updates > 0 && wall_s > 0 ? json(node_updates / wall_s / 1e6) : json();
  return j;
}

json result_head(const Case& c, const std::string& tier, const std::string& commit,
                 const json& overrides) {
  return {{"case", c.name},
          {"title", c.title},
          {"source", c.source},
          {"tier", tier},
          {"protocol", c.protocol->name},
          {"commit", commit},
          {"date", utc_now()},
          {"assumed", c.assumed},
          {"overrides", overrides},
          {"units", units_of(*c.protocol)}};
}

std::vector<CheckResult> complete_result(json& result, const Case& c, const References& refs,
                                         const json& points, const std::string& error,
                                         const std::string& unmeasured) {
  auto checks = evaluate_checks(c, refs, points);
  if (!error.empty())
    for (auto& k : checks)
      if (k.status == Status::skip) {
        k.status = Status::error;
        k.detail = "not measured: " + unmeasured;
      }
  std::set<std::string> effects;
  for (const auto& point : points)
    for (const auto& e : point.at("effects")) effects.insert(e.get<std::string>());
  json jc = json::array();
  for (const auto& k : checks) jc.push_back(to_json(k));
  result["effects"] = effects;
  result["points"] = points;
  result["checks"] = jc;
  result["cost"] = total_cost(points);
  if (c.protocol->summarize && !points.empty()) result["summary"] = c.protocol->summarize(points);
  result["status"] = to_string(error.empty() ? overall(checks) : Status::error);
  if (!error.empty()) result["error"] = error;
  return checks;
}

void print_checks(const std::string& name, const std::vector<CheckResult>& checks) {
  for (const auto& c : checks) {
    std::printf("  %-6s %-40s", to_string(c.status).c_str(), c.name.c_str());
    if (c.measured) std::printf(" measured %.5g", *c.measured);
    if (c.reference) std::printf(" reference %.5g", *c.reference);
    if (c.bounds) std::printf(" bounds [%.5g, %.5g]", c.bounds->first, c.bounds->second);
    if (!c.unit.empty()) std::printf(" %s", c.unit.c_str());
    if (!c.at.empty()) std::printf("  at %s", c.at.dump().c_str());
    if (!c.detail.empty()) std::printf("  (%s)", c.detail.c_str());
    std::printf("\n");
  }
  std::printf("%s: %zu checks\n", name.c_str(), checks.size());
}

int exit_code(Status s) { return s == Status::pass ? 0 : s == Status::error ? 3 : 1; }

}  // namespace cytosol::harness
