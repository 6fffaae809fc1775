#include "harness/checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cytosol::harness {

std::string to_string(Status s) {
  switch (s) {
    case Status::pass:
      return "PASS";
    case Status::fail:
      return "FAIL";
    case Status::error:
      return "ERROR";
    case Status::skip:
      return "SKIP";
    case Status::xfail:
      return "XFAIL";
    case Status::xpass:
      return "XPASS";
    case Status::calibrated:
      return "CALIBRATED";
  }
  return "?";
}

bool within_tolerance(double m, double r, double rel, double abs) {
  return std::isfinite(m) && std::abs(m - r) <= abs + rel * std::abs(r);
}

bool within_bounds(double m, double lo, double hi) {
  return std::isfinite(m) && m >= lo && m <= hi;
}

namespace {
std::string unit_of(const Case& c, const std::string& measure) {
  for (const auto& m : c.protocol->measures)
    if (m.name == measure) return m.unit;
  return "";
}

// The assumed value that was chosen to land on this check's reference at this point, if any.
const Calibration* calibrated_by(const Case& c, const Check& k, const json& point) {
  for (const auto& cal : c.calibrations)
    if (std::find(cal.references.begin(), cal.references.end(), k.reference) !=
            cal.references.end() &&
        point_matches(point["parameters"], cal.at))
      return &cal;
  return nullptr;
}

CheckResult evaluate_one(const Case& c, const Check& k, const CheckResult& base, const json& point,
                         const References& refs) {
  CheckResult r = base;
  const json& measured = point["measured"];
  if (!measured.contains(k.measure) || !measured[k.measure].is_number()) {
    r.status = Status::error;
    r.detail = "the run did not produce " + k.measure;
    return r;
  }
  const double m = measured[k.measure].get<double>();
  r.measured = m;
  if (measured.contains(k.measure + "_stderr") && measured[k.measure + "_stderr"].is_number())
    r.measured_stderr = measured[k.measure + "_stderr"].get<double>();
  bool ok = true;
  if (k.bounds) {
    ok = within_bounds(m, k.bounds->first, k.bounds->second);
  }
  if (!k.reference.empty() && refs.at(k.reference).contains("value")) {
    const double ref = refs.at(k.reference)["value"].get<double>();
    r.reference = ref;
    // The stated tolerance (the paper's last digit, the model's systematic) plus n_sigma
    // standard errors of the scatter; one seeding has no scatter to add.
    double allowed = stated_tolerance(k, ref);
    bool known = k.rel || k.abs;
    if (k.n_sigma) {
      const std::string se = k.measure + "_stderr";
      const double s = measured.contains(se) ? measured[se].get<double>() : NAN;
      // A reference that is itself a noisy measurement (another code's) gives its own error.
      const double sigma = std::hypot(s, refs.at(k.reference).value("stderr", 0.0));
      if (std::isfinite(sigma)) allowed += *k.n_sigma * sigma, known = true;
    }
    if (k.rel || k.abs || k.n_sigma) ok = ok && known && within_tolerance(m, ref, 0.0, allowed);
    // The scatter may widen the window over the null: then the check tests nothing.
    if (k.null && k.n_sigma && within_tolerance(*k.null, ref, 0.0, allowed)) {
      r.status = Status::error;
      r.detail = "the window widened by the scatter holds the null " + std::to_string(*k.null) +
                 ": more seedings, or a check on the effect";
      return r;
    }
  }
  const Calibration* cal = ok && k.xfail.empty() ? calibrated_by(c, k, point) : nullptr;
  if (cal) {
    r.status = Status::calibrated;
    r.detail =
        cal->key + " was chosen to land on this entry: within tolerance, reproducing nothing";
  } else if (k.xfail.empty()) {
    r.status = ok ? Status::pass : Status::fail;
  } else {
    r.status = ok ? Status::xpass : Status::xfail;
  }
  return r;
}
// One point per group of the matching points that differ only in `over`: the measure's mean,
// and its standard error when there are two or more.
std::vector<json> means_over(const Check& k, const std::vector<const json*>& pts) {
  std::vector<json> groups;
  std::vector<std::vector<double>> values;
  for (const json* p : pts) {
    json key = (*p)["parameters"];
    key.erase(k.over);
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const json& x) { return x["parameters"] == key; });
    if (g == groups.end()) {
      groups.push_back({{"parameters", key}, {"measured", json::object()}});
      values.emplace_back();
      g = groups.end() - 1;
    }
    const json& m = (*p)["measured"];
    values[g - groups.begin()].push_back(
        m.contains(k.measure) && m[k.measure].is_number() ? m[k.measure].get<double>() : NAN);
  }
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::vector<double>& v = values[i];
    const double n = static_cast<double>(v.size());
    double mean = 0.0, ss = 0.0;
    for (double x : v) mean += x / n;
    for (double x : v) ss += (x - mean) * (x - mean);
    if (std::isnan(mean)) continue;  // a seeding that did not measure it: the check says so
    groups[i]["measured"][k.measure] = mean;
    if (v.size() > 1) groups[i]["measured"][k.measure + "_stderr"] = std::sqrt(ss / (n - 1) / n);
    groups[i]["seedings"] = v.size();
  }
  return groups;
}

// Strictly monotone, or constant within a tolerance, along a parameter over the matching points.
CheckResult evaluate_order(const Check& k, CheckResult r, const std::vector<const json*>& pts) {
  std::vector<std::pair<double, double>> xy;
  for (const json* p : pts) {
    const json& m = (*p)["measured"];
    if (!m.contains(k.measure) || !m[k.measure].is_number()) {
      r.status = Status::error;
      r.detail = "the run did not produce " + k.measure;
      return r;
    }
    xy.emplace_back((*p)["parameters"][k.along].get<double>(), m[k.measure].get<double>());
  }
  std::sort(xy.begin(), xy.end());
  bool ok = xy.size() >= 2;
  std::ostringstream seq;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    seq << (i ? ", " : "") << k.along << " " << xy[i].first << ": " << xy[i].second;
    if (i == 0) continue;
    if (k.order == "constant")
      ok = ok &&
           within_tolerance(xy[i].second, xy[0].second, k.rel.value_or(0.0), k.abs.value_or(0.0));
    else
      ok = ok && (k.order == "increasing" ? xy[i].second > xy[i - 1].second
                                          : xy[i].second < xy[i - 1].second);
  }
  r.detail = k.order + " along " + k.along + " (" + seq.str() + ")";
  if (xy.size() < 2) r.detail = "fewer than two points in this tier";
  r.status = xy.size() < 2     ? Status::skip
             : k.xfail.empty() ? (ok ? Status::pass : Status::fail)
                               : (ok ? Status::xpass : Status::xfail);
  return r;
}
}  // namespace

std::vector<CheckResult> evaluate_checks(const Case& c, const References& refs,
                                         const json& points) {
  std::vector<CheckResult> out;
  for (const auto& k : c.checks) {
    CheckResult base;
    base.name = k.name;
    base.measure = k.measure;
    base.reference_name = k.reference;
    base.unit = unit_of(c, k.measure);
    base.why = k.why;
    base.xfail = k.xfail;
    base.finding = k.finding;
    base.proxy = k.proxy;
    base.variant = k.variant;
    base.rel = k.rel;
    base.abs = k.abs;
    base.n_sigma = k.n_sigma;
    base.bounds = k.bounds;
    base.null = k.null;
    base.rel_effect = k.rel_effect;
    base.no_null = k.no_null;
    base.at = k.at;
    std::vector<const json*> matching;
    for (const auto& p : points)
      if (point_matches(p["parameters"], k.at)) matching.push_back(&p);
    if (matching.empty()) {
      base.status = Status::skip;
      base.detail = "no point of this run matches its at (not in this tier, or left out by --only)";
      out.push_back(base);
      continue;
    }
    // Seedings of one point become one point: their mean and its standard error.
    std::vector<json> means;
    if (!k.over.empty()) {
      means = means_over(k, matching);
      matching.clear();
      for (const json& g : means) matching.push_back(&g);
    }
    if (!k.order.empty()) {
      out.push_back(evaluate_order(k, base, matching));
      continue;
    }
    for (const json* p : matching) {
      CheckResult r = evaluate_one(c, k, base, *p, refs);
      // A check over several points says which point each result judged.
      if (matching.size() > 1 || !k.over.empty()) r.at = (*p)["parameters"];
      if (!k.over.empty()) {
        const int n = p->value("seedings", 0);
        const std::string mean = n == 1 ? "one point over " + k.over + ", no scatter"
                                        : "mean of " + std::to_string(n) + " points over " + k.over;
        r.detail = r.detail.empty() ? mean : mean + "; " + r.detail;
      }
      out.push_back(r);
    }
  }
  return out;
}

Status overall(const std::vector<CheckResult>& checks) {
  Status s = Status::pass;
  for (const auto& c : checks) {
    if (c.status == Status::error) return Status::error;
    if (c.status == Status::fail || c.status == Status::xpass) s = Status::fail;
  }
  return s;
}

json to_json(const CheckResult& r) {
  json j = {{"name", r.name},
            {"measure", r.measure},
            {"unit", r.unit},
            {"status", to_string(r.status)},
            {"pass", r.status == Status::pass},
            {"why", r.why}};
  auto opt = [&](const char* key, const std::optional<double>& v) {
    j[key] = v ? json(*v) : json();
  };
  opt("measured", r.measured);
  if (r.measured_stderr) j["measured_stderr"] = *r.measured_stderr;
  opt("reference", r.reference);
  opt("rel", r.rel);
  opt("abs", r.abs);
  opt("n_sigma", r.n_sigma);
  if (r.null) j["null"] = *r.null;
  if (r.rel_effect) j["rel_effect"] = *r.rel_effect;
  if (!r.no_null.empty()) j["no_null"] = r.no_null;
  if (r.bounds) j["bounds"] = {r.bounds->first, r.bounds->second};
  if (!r.reference_name.empty()) j["reference_name"] = r.reference_name;
  if (!r.at.empty()) j["at"] = r.at;
  if (!r.xfail.empty()) j["xfail"] = r.xfail;
  if (!r.finding.empty()) j["finding"] = r.finding;
  if (!r.proxy.empty()) j["proxy"] = r.proxy;
  if (!r.variant.empty()) j["variant"] = r.variant;
  if (!r.detail.empty()) j["detail"] = r.detail;
  return j;
}

}  // namespace cytosol::harness
