#include "harness/plan/plan.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

#include "harness/plan/point_work.hpp"

namespace cytosol::harness {
namespace {

double stage_seconds(const Stage& s, double steps, const Rates& r) {
  return steps * (s.fluid_nodes / (r.fluid_mlups * 1e6) +
                  s.membrane_nodes / r.membrane_node_steps_s + s.particles / r.particle_steps_s);
}

PointPlan plan_point(const json& point, const Case& c, const Rates& r) {
  const PointWork w = point_work(c.protocol->name, Params(point, c.effects));
  PointPlan p;
  p.parameters = point;
  const double relax = w.relaxed_particles * w.seedings /
                       (w.in_cell ? r.confined_particle_seedings_s : r.relaxed_particle_seedings_s);
  p.seconds_min = p.seconds_max = relax;
  double membrane = 0, particles = w.relaxed_particles;
  for (const auto& s : w.stages) {
    p.seconds_min += stage_seconds(s, s.steps_min, r);
    p.seconds_max += stage_seconds(s, s.steps_max, r);
    membrane = std::max(membrane, s.membrane_nodes);
    particles = std::max(particles, s.particles);
  }
  p.memory_bytes =
      r.process_bytes +
      w.fluid_nodes_max * (w.f32 ? r.fluid_bytes_per_node_f32 : r.fluid_bytes_per_node_f64) +
      membrane * r.membrane_bytes_per_node + particles * r.particle_bytes;
  return p;
}

// Names each point by its values of a few keys that tell the tier's points apart, chosen
// greedily (the key that separates the most pairs still alike, first): what `cytosol run
// --only` needs to run that point alone. Identical points share a name (and both run).
void name_points(std::vector<PointPlan>& points) {
  if (points.empty()) return;
  auto alike = [&](const std::vector<std::string>& keys) {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < points.size(); ++i)
      for (std::size_t j = i + 1; j < points.size(); ++j)
        if (std::all_of(keys.begin(), keys.end(), [&](const std::string& k) {
              return points[i].parameters[k] == points[j].parameters[k];
            }))
          pairs.emplace_back(i, j);
    return pairs;
  };
  std::vector<std::string> keys;
  for (auto left = alike(keys); !left.empty();) {
    std::string best;
    std::size_t separated = 0;
    for (const auto& item : points.front().parameters.items()) {
      const std::string& k = item.key();  // not a binding: clang 14 (ci/fuzz) cannot capture one
      const auto n = std::count_if(left.begin(), left.end(), [&](const auto& ij) {
        return points[ij.first].parameters[k] != points[ij.second].parameters[k];
      });
      if (std::size_t(n) > separated) best = k, separated = std::size_t(n);
    }
    if (best.empty()) break;  // identical points
    keys.push_back(best);
    left = alike(keys);
  }
  if (keys.empty()) keys.push_back(points.front().parameters.begin().key());
  for (auto& p : points)
    for (const auto& k : keys) p.only[k] = p.parameters[k];
}

std::string hours(double s) {
  char buf[32];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.2f h", s / 3600);
  return buf;
}

std::string megabytes(double b) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f MB", b / 1e6);
  return buf;
}

}  // namespace

std::optional<double> tier_budget_s(const std::string& tier) {
  if (tier == "nightly") return 8 * 3600.0;
  return std::nullopt;
}

TierPlan plan_tier(const std::vector<std::string>& case_paths, const std::string& tier,
                   const json& overrides, const Rates& rates, const References& refs) {
  TierPlan plan;
  plan.tier = tier;
  plan.budget_s = tier_budget_s(tier);
  for (const auto& path : case_paths) {
    const Case c = load_case(path, refs);
    CasePlan cp;
    cp.name = c.name, cp.path = path, cp.has_tier = c.tiers.contains(tier);
    if (cp.has_tier)
      for (const auto& point : resolve_points(c, tier, overrides))
        cp.points.push_back(plan_point(point, c, rates));
    name_points(cp.points);
    for (const auto& p : cp.points) {
      plan.seconds_min += p.seconds_min;
      plan.seconds_max += p.seconds_max;
      plan.peak_memory_bytes = std::max(plan.peak_memory_bytes, p.memory_bytes);
    }
    plan.cases.push_back(std::move(cp));
  }
  return plan;
}

json to_json(const TierPlan& plan) {
  json cases = json::array();
  for (const auto& c : plan.cases) {
    json points = json::array();
    for (const auto& p : c.points)
      points.push_back({{"parameters", p.parameters},
                        {"only", p.only},
                        {"seconds_min", p.seconds_min},
                        {"seconds_max", p.seconds_max},
                        {"memory_bytes", p.memory_bytes}});
    cases.push_back(
        {{"case", c.name}, {"path", c.path}, {"has_tier", c.has_tier}, {"points", points}});
  }
  return {{"tier", plan.tier},
          {"budget_s", plan.budget_s ? json(*plan.budget_s) : json()},
          {"seconds_min", plan.seconds_min},
          {"seconds_max", plan.seconds_max},
          {"peak_memory_bytes", plan.peak_memory_bytes},
          {"over_budget", plan.over_budget()},
          {"cases", cases}};
}

void print_plan(const TierPlan& plan, std::ostream& out) {
  out << "plan of tier " << plan.tier
      << ": predicted wall time from steady at the first chance to every "
      << "point at its step cap, and memory\n";
  std::size_t n = 0, without = 0;
  for (const auto& c : plan.cases) {
    if (!c.has_tier) {
      out << c.name << ": no " << plan.tier << " tier\n";
      ++without;
      continue;
    }
    double lo = 0, hi = 0;
    for (const auto& p : c.points) lo += p.seconds_min, hi += p.seconds_max;
    out << c.name << ": " << c.points.size() << " points, " << hours(lo) << " .. " << hours(hi)
        << "\n";
    for (const auto& p : c.points)
      out << "  " << p.only.dump() << "  " << hours(p.seconds_min) << " .. " << hours(p.seconds_max)
          << ", " << megabytes(p.memory_bytes) << "\n";
    n += c.points.size();
  }
  out << "total: " << n << " points in " << plan.cases.size() - without << " cases";
  if (without) out << " (" << without << " without a " << plan.tier << " tier)";
  out << ", " << hours(plan.seconds_min) << " .. " << hours(plan.seconds_max) << ", peak memory "
      << megabytes(plan.peak_memory_bytes) << "; budget ";
  if (plan.budget_s)
    out << hours(*plan.budget_s) << ": "
        << (plan.over_budget() ? "OVER (at the step caps)" : "within") << "\n";
  else
    out << "none\n";
}

}  // namespace cytosol::harness
