#include "harness/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "harness/case_templates.hpp"
#include "harness/effects.hpp"
#include "harness/snapshot/snapshot_series.hpp"

namespace cytosol::harness {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& key, const std::string& what) {
  throw CaseError(path + ": " + key + ": " + what);
}

// A case is a scene: its reasons are a sentence each, and what was measured to reach them is
// in docs/findings/, linked by "finding".
constexpr std::size_t kReasonChars = 200;
constexpr std::size_t kVariantChars = 80;  // a name, scored as a row group of its own
constexpr std::size_t kNotesChars = 300;

std::string short_text(const json& obj, const std::string& key, std::size_t limit,
                       const std::string& path, const std::string& prefix) {
  if (!obj.contains(key)) return {};
  if (!obj[key].is_string()) fail(path, prefix + key, "expected a string, got " + obj[key].dump());
  std::string text = obj[key].get<std::string>();
  if (text.size() > limit)
    fail(path, prefix + key,
         "at most " + std::to_string(limit) + " characters (got " + std::to_string(text.size()) +
             "): one sentence here; the measurements behind it go in docs/findings/, linked by "
             "\"finding\"");
  return text;
}

// Which expansion of a for_each check an error is about.
std::string for_each_label(const json& check) {
  return check.value("measure", "") + " at " + check.value("at", json::object()).dump();
}

// "<file>.md#<anchor>": an entry of docs/findings/.
std::string finding_link(const json& obj, const std::string& path, const std::string& prefix) {
  if (!obj.contains("finding")) return {};
  const json& f = obj["finding"];
  const std::string text = f.is_string() ? f.get<std::string>() : "";
  const auto hash = text.find(".md#");
  if (hash == std::string::npos || hash == 0 || hash + 4 == text.size())
    fail(path, prefix + "finding",
         "expected \"<file>.md#<anchor>\" (an entry of docs/findings/), got " + f.dump());
  return text;
}

void require_only(const json& obj, const std::vector<TopKey>& keys, const std::string& path,
                  const std::string& prefix) {
  for (const auto& item : obj.items()) {
    const std::string& k = item.key();  // not a binding: clang 14 (ci/fuzz) cannot capture one
    if (std::none_of(keys.begin(), keys.end(), [&](const TopKey& t) { return t.key == k; })) {
      std::string known;
      for (const auto& t : keys) known += (known.empty() ? "" : ", ") + t.key;
      fail(path, prefix + k, "unknown key (expected one of " + known + ")");
    }
  }
  for (const auto& t : keys)
    if (t.required && !obj.contains(t.key)) fail(path, prefix + t.key, "missing (" + t.doc + ")");
}

std::string get_string(const json& obj, const std::string& key, const std::string& path,
                       const std::string& prefix) {
  if (!obj.contains(key)) return {};
  if (!obj[key].is_string()) fail(path, prefix + key, "expected a string, got " + obj[key].dump());
  return obj[key].get<std::string>();
}

}  // namespace

std::string unknown_parameter(const ProtocolSpec& p, const std::string& key) {
  std::string what = "unknown parameter of protocol " + p.name;
  const auto fg = key.find("_fg");
  if (fg == std::string::npos) return what;
  const std::string renamed = std::string(key).replace(fg, 3, "_pg");
  if (find_key(p.parameters, renamed))
    what += "; the mass unit 1e-15 kg is a picogram: the key is now " + renamed;
  return what;
}

namespace {

// A parameter object: every key known to the protocol and of the right type and range.
void check_parameters(const json& obj, const ProtocolSpec& p, const std::string& path,
                      const std::string& prefix) {
  if (!obj.is_object()) fail(path, prefix, "expected an object of parameters");
  for (const auto& [k, v] : obj.items()) {
    const KeySpec* spec = find_key(p.parameters, k);
    if (!spec) fail(path, prefix + "." + k, unknown_parameter(p, k));
    spec->validate(v, path + ": " + prefix + "." + k);
  }
}

void check_sweep(const json& obj, const ProtocolSpec& p, const std::string& path,
                 const std::string& prefix) {
  if (!obj.is_object()) fail(path, prefix, "expected an object: parameter -> list of values");
  for (const auto& [k, v] : obj.items()) {
    const KeySpec* spec = find_key(p.parameters, k);
    if (!spec) fail(path, prefix + "." + k, unknown_parameter(p, k));
    if (!v.is_array() || v.empty()) fail(path, prefix + "." + k, "expected a non-empty list");
    for (std::size_t i = 0; i < v.size(); ++i)
      spec->validate(v[i], path + ": " + prefix + "." + k + "[" + std::to_string(i) + "]");
  }
}

void check_points(const json& arr, const ProtocolSpec& p, const std::string& path,
                  const std::string& prefix) {
  if (!arr.is_array()) fail(path, prefix, "expected a list of parameter objects");
  for (std::size_t i = 0; i < arr.size(); ++i)
    check_parameters(arr[i], p, path, prefix + "[" + std::to_string(i) + "]");
}

const std::vector<TopKey>& tier_keys() {
  static const std::vector<TopKey> keys = {
      {"parameters", "object", "parameter values for this tier, over the case's", false},
      {"sweep", "object", "replaces the case's sweep lists for the keys it names", false},
      {"points", "list", "replaces the case's points", false},
      {"snapshots", "object",
       "the tier's points write VTK snapshots beside the result (README, \"Snapshots\"): "
       "{\"every_us\": T (0: the protocol's moments alone), \"fluid\": box, none or slab_x|y|z}; "
       "`cytosol run --snapshot-every-us` replaces it",
       false},
  };
  return keys;
}

const std::vector<TopKey>& assumed_keys() {
  static const std::vector<TopKey> keys = {
      {"key", "string", "the parameter (or model constant) the paper does not give", true},
      {"value", "any", "the value chosen", true},
      {"why", "string", "the physical reasoning, one sentence (at most 200 characters)", true},
      {"finding", "string", "`<file>.md#<anchor>`: the entry of docs/findings/ that measured it",
       false},
      {"calibrated_from", "object",
       "{\"reference\": entry or list of entries, \"at\": {parameters}}: the value was chosen to "
       "land on "
       "these paper numbers, so the checks against them at these points report CALIBRATED, not "
       "PASS",
       false},
  };
  return keys;
}

Calibration calibration(const json& a, const ProtocolSpec& p, const References& refs,
                        const std::string& path, const std::string& prefix) {
  const std::string at = prefix + "calibrated_from.";
  const json& j = a["calibrated_from"];
  if (!j.is_object() || !j.contains("reference"))
    fail(path, at,
         "expected {\"reference\": the entry (or entries) the value was chosen from, \"at\": "
         "{...}}");
  Calibration k;
  k.key = a["key"].is_string() ? a["key"].get<std::string>() : a["key"].dump();
  const json names = j["reference"].is_array() ? j["reference"] : json::array({j["reference"]});
  for (const auto& n : names) {
    if (!n.is_string() || !refs.has(n.get<std::string>()))
      fail(path, at + "reference",
           "no entry " + n.dump() + " in reference/*.json: a calibration names its source");
    k.references.push_back(n.get<std::string>());
  }
  if (k.references.empty())
    fail(path, at + "reference", "a calibration names the entries it was chosen from");
  if (j.contains("at")) {
    check_parameters(j["at"], p, path, at + "at");
    k.at = j["at"];
  }
  return k;
}

// "null" (the measure without the physics under test) or "no_null" (why none exists), and
// "rel_effect": a tolerance on r - null, the effect the check is about, held as abs.
void parse_null(const json& j, const std::string& at, const std::string& path,
                const References& refs, Check& k) {
  if (j.contains("null")) {
    if (!j["null"].is_number())
      fail(path, at + "null",
           "expected a number: the measure's value with the physics under test absent, got " +
               j["null"].dump());
    k.null = j["null"].get<double>();
  }
  k.no_null = short_text(j, "no_null", kReasonChars, path, at);
  if (k.null && !k.no_null.empty())
    fail(path, at + "no_null", "a check states its null or why none exists, not both");
  if (!j.contains("rel_effect")) return;
  if (!j["rel_effect"].is_number() || j["rel_effect"].get<double>() < 0)
    fail(path, at + "rel_effect", "expected a non-negative number, got " + j["rel_effect"].dump());
  if (!k.null) fail(path, at + "rel_effect", "a tolerance on the effect needs the check's null");
  if (k.rel || k.abs)
    fail(path, at + "rel_effect", "rel_effect replaces rel and abs: give one of them");
  if (k.reference.empty() || !refs.at(k.reference).contains("value"))
    fail(path, at + "rel_effect", "a tolerance on the effect needs a reference value");
  k.rel_effect = j["rel_effect"].get<double>();
  k.abs = *k.rel_effect * std::abs(refs.at(k.reference)["value"].get<double>() - *k.null);
}

Check parse_check(const json& j, const std::string& at, const Case& c, const References& refs) {
  if (!j.is_object()) fail(c.path, at, "expected an object");
  require_only(j, check_keys(), c.path, at);
  Check k;
  k.measure = get_string(j, "measure", c.path, at);
  if (std::none_of(c.protocol->measures.begin(), c.protocol->measures.end(),
                   [&](const MeasureSpec& m) { return m.name == k.measure; }))
    fail(c.path, at + "measure",
         "protocol " + c.protocol->name + " measures no '" + k.measure + "'");
  k.name = j.contains("name") ? get_string(j, "name", c.path, at) : k.measure;
  k.why = short_text(j, "why", kReasonChars, c.path, at);
  if (k.why.empty()) fail(c.path, at + "why", "every tolerance needs a reason");
  k.xfail = short_text(j, "xfail", kReasonChars, c.path, at);
  k.finding = finding_link(j, c.path, at);
  k.proxy = short_text(j, "proxy", kReasonChars, c.path, at);
  k.variant = short_text(j, "variant", kVariantChars, c.path, at);
  if (!k.xfail.empty() && k.finding.empty())
    fail(c.path, at + "finding",
         "a known miss names the finding that measured it (\"<file>.md#<anchor>\")");
  if (j.contains("at")) {
    check_parameters(j["at"], *c.protocol, c.path, at + "at");
    k.at = j["at"];
  }
  k.reference = get_string(j, "reference", c.path, at);
  if (!k.reference.empty() && !refs.has(k.reference))
    fail(c.path, at + "reference", "no entry '" + k.reference + "' in reference/*.json");
  auto tol = [&](const char* key) -> std::optional<double> {
    if (!j.contains(key)) return std::nullopt;
    if (!j[key].is_number() || j[key].get<double>() < 0)
      fail(c.path, at + key, "expected a non-negative number, got " + j[key].dump());
    return j[key].get<double>();
  };
  k.rel = tol("rel");
  k.abs = tol("abs");
  k.n_sigma = tol("n_sigma");
  auto read_bounds = [&](const json& b, const std::string& where) {
    if (!b.is_array() || b.size() != 2 || !b[0].is_number() || !b[1].is_number() ||
        b[0].get<double>() > b[1].get<double>())
      fail(c.path, where, "expected [lo, hi] with lo <= hi, got " + b.dump());
    return std::make_pair(b[0].get<double>(), b[1].get<double>());
  };
  if (j.contains("bounds")) k.bounds = read_bounds(j["bounds"], at + "bounds");
  const bool ref_bounds = !k.reference.empty() && refs.at(k.reference).contains("bounds");
  if (ref_bounds && !k.bounds)
    k.bounds = read_bounds(refs.at(k.reference)["bounds"], at + "reference");
  k.over = get_string(j, "over", c.path, at);
  if (!k.over.empty() && !find_key(c.protocol->parameters, k.over))
    fail(c.path, at + "over", "expected a parameter of protocol " + c.protocol->name);
  k.along = get_string(j, "along", c.path, at);
  k.order = get_string(j, "order", c.path, at);
  if (!k.along.empty() || !k.order.empty()) {
    if (!find_key(c.protocol->parameters, k.along))
      fail(c.path, at + "along", "expected a parameter of protocol " + c.protocol->name);
    if (k.order != "increasing" && k.order != "decreasing" && k.order != "constant")
      fail(c.path, at + "order",
           "expected increasing, decreasing or constant, got \"" + k.order + "\"");
    if (!k.reference.empty() || k.bounds || k.n_sigma)
      fail(c.path, at + "order", "an ordering check takes no reference, bounds or n_sigma");
    if (j.contains("null") || j.contains("rel_effect"))
      fail(c.path, at + "null",
           "an ordering check compares its points with each other: its null is no dependence "
           "along `along`, which a strict order fails; a constant order states no_null");
    k.no_null = short_text(j, "no_null", kReasonChars, c.path, at);
    if ((k.order == "constant") != bool(k.rel || k.abs))
      fail(c.path, at + "order",
           "constant takes rel or abs (against the first point along `along`); increasing and "
           "decreasing take no tolerance");
    return k;
  }
  parse_null(j, at, c.path, refs, k);
  const bool has_tol = k.rel || k.abs || k.n_sigma;
  if (!k.bounds && k.reference.empty())
    fail(c.path, at + "reference", "a check needs a reference or bounds");
  if (!k.bounds && !has_tol)
    fail(c.path, at + "rel", "a check against a value needs rel, abs or n_sigma");
  const auto window = static_window(k, refs);
  if (k.null && window && *k.null >= window->first && *k.null <= window->second) {
    std::ostringstream msg;
    msg << "the window [" << window->first << ", " << window->second << "] holds the null "
        << *k.null
        << ": the check would pass without the physics it tests (narrow it, or check the effect "
           "itself with rel_effect)";
    fail(c.path, at + "null", msg.str());
  }
  return k;
}

json cartesian(const json& sweep) {
  json points = json::array({json::object()});
  for (const auto& [k, values] : sweep.items()) {
    json next = json::array();
    for (const auto& p : points)
      for (const auto& v : values) {
        json q = p;
        q[k] = v;
        next.push_back(q);
      }
    points = next;
  }
  return points;
}

}  // namespace

const std::vector<TopKey>& case_keys() {
  static const std::vector<TopKey> keys = {
      {"case", "string", "the case's name; must equal the file name without .json", true},
      {"title", "string", "one line saying what it measures", true},
      {"source", "string", "the table, figure or section of the paper it reproduces", true},
      {"protocol", "string", "the computational experiment (see the protocol list below)", true},
      {"effects", "list of strings",
       "the effects the scene builds (see the effect list below); an optional one is built only "
       "where named",
       true},
      {"parameters", "object", "protocol parameters (see the protocol's table)", false},
      {"sweep", "object", "parameter -> list of values; the run covers their cartesian product",
       false},
      {"points", "list", "explicit parameter objects, each crossed with the sweep", false},
      {"tiers", "object",
       "`quick` (ctest), `nightly` (ci/nightly: the points that decide the checks, within 8 h on 2 "
       "cores) and `full` (the paper's whole study): parameters/sweep/points per tier",
       true},
      {"assumed", "list", "every value the paper does not give: {key, value, why}", false},
      {"checks", "list", "measured against reference (see the check keys)", true},
      {"notes", "string",
       "a few sentences for the reader (at most 300 characters); the case's measurements are in "
       "docs/findings/<case>.md",
       false},
      {"extend", "string",
       "another case of the same folder whose scene this one varies: it inherits protocol, "
       "effects, parameters (laid under its own, key by key), sweep, points, tiers and assumed, "
       "unless it gives them",
       false},
  };
  return keys;
}

const std::vector<TopKey>& check_keys() {
  static const std::vector<TopKey> keys = {
      {"name", "string", "label in the report (default: the measure)", false},
      {"measure", "string", "one of the protocol's measures", true},
      {"at", "object", "the parameter values of the point it applies to (default: every point)",
       false},
      {"reference", "string", "an entry of reference/*.json", false},
      {"rel", "number >= 0", "relative tolerance: pass when |m - r| <= abs + rel |r|", false},
      {"abs", "number >= 0", "absolute tolerance, in the measure's unit", false},
      {"n_sigma", "number >= 0",
       "pass when |m - r| <= n_sigma * standard error of m; beside rel or abs it adds to their "
       "window (the paper's last digit or the model's systematic, plus the scatter)",
       false},
      {"over", "string",
       "a parameter the matching points differ in only (`seed`: the seedings): the check judges "
       "their mean, its standard error the scatter over them",
       false},
      {"bounds", "[lo, hi]", "pass when lo <= m <= hi (or taken from the reference)", false},
      {"why", "string",
       "the reason for this tolerance, one sentence (at most 200 characters; required)", true},
      {"xfail", "string",
       "a known miss and its cause, one sentence (at most 200 characters): FAIL is reported as "
       "XFAIL; needs `finding`",
       false},
      {"finding", "string",
       "`<file>.md#<anchor>`: the entry of docs/findings/ with the measurements behind the check",
       false},
      {"proxy", "string",
       "how the checked point differs from the paper's experiment (e.g. no DPs where the table has "
       "them): the report scores it apart, never as a reproduction",
       false},
      {"null", "number",
       "the measure's value with the physics under test absent (the bare fluid's viscosity for a "
       "particle viscosity, v_inf for a wall effect, the relaxed diameter for a stretch): refused "
       "when the check's window holds it",
       false},
      {"no_null", "string",
       "why the check has no null (a health or conservation check, an invariance), one sentence; "
       "a strictly ordered check needs neither: no dependence fails it",
       false},
      {"rel_effect", "number >= 0",
       "tolerance on the effect itself: pass when |m - r| <= rel_effect |r - null| (needs null and "
       "a reference value; replaces rel and abs)",
       false},
      {"variant", "string",
       "the model setting, not the paper's default (Table A4, the group's friction rule), that the "
       "point needs, as a short name (e.g. \"hybrid local area, c* 1.7 r_h\"): the report scores "
       "each variant apart from the default model",
       false},
      {"for_each", "object",
       "key -> list of values (or \"sweep\": the case's sweep list of that parameter): one check "
       "per combination; a parameter is set in `at`, `measure` sets the measure, `{key}` in name "
       "and reference is replaced by the value",
       false},
      {"along", "string", "ordering check: the parameter the matching points are sorted by", false},
      {"order", "string",
       "ordering check: `increasing` or `decreasing` (strictly) along `along`, or `constant` "
       "(every point within rel/abs of the first)",
       false},
  };
  return keys;
}

Case parse_case(const json& written, const std::string& path, const References& refs) {
  if (!written.is_object()) fail(path, "(top level)", "expected a JSON object");
  const json doc = resolve_extend(written, path);
  require_only(doc, case_keys(), path, "");
  Case c;
  c.path = path;
  c.name = get_string(doc, "case", path, "");
  const std::string stem = std::filesystem::path(path).stem().string();
  if (!path.empty() && c.name != stem)
    fail(path, "case", "expected \"" + stem + "\" (the file name), got \"" + c.name + "\"");
  c.title = get_string(doc, "title", path, "");
  c.source = get_string(doc, "source", path, "");
  c.notes = short_text(doc, "notes", kNotesChars, path, "");
  const std::string proto = get_string(doc, "protocol", path, "");
  c.protocol = find_protocol(proto);
  if (!c.protocol) {
    std::string known;
    for (const auto& p : protocols()) known += (known.empty() ? "" : ", ") + p.name;
    fail(path, "protocol", "expected one of " + known + ", got \"" + proto + "\"");
  }
  const json& eff = doc["effects"];
  if (!eff.is_array()) fail(path, "effects", "expected a list of effect names");
  for (const auto& e : eff) {
    if (!e.is_string()) fail(path, "effects", "expected an effect's name, got " + e.dump());
    const auto name = e.get<std::string>();
    if (const std::string renamed = renamed_effect(name); !renamed.empty())
      fail(path, "effects", renamed);
    if (!find_effect(name)) {
      std::string known;
      for (const auto& r : effects()) known += (known.empty() ? "" : ", ") + r.name;
      fail(path, "effects", "unknown effect " + e.dump() + " (expected one of " + known + ")");
    }
    const auto& req = c.protocol->required_effects;
    const auto& opt = c.protocol->optional_effects;
    if (std::find(req.begin(), req.end(), name) == req.end() &&
        std::find(opt.begin(), opt.end(), name) == opt.end())
      fail(path, "effects", "protocol " + proto + " cannot build effect \"" + name + "\"");
    c.effects.push_back(name);
  }
  for (const auto& r : c.protocol->required_effects)
    if (std::find(c.effects.begin(), c.effects.end(), r) == c.effects.end())
      fail(path, "effects", "protocol " + proto + " needs effect \"" + r + "\"");
  if (doc.contains("parameters")) {
    check_parameters(doc["parameters"], *c.protocol, path, "parameters");
    c.parameters = doc["parameters"];
  }
  if (doc.contains("sweep")) {
    check_sweep(doc["sweep"], *c.protocol, path, "sweep");
    c.sweep = doc["sweep"];
  }
  if (doc.contains("points")) {
    check_points(doc["points"], *c.protocol, path, "points");
    c.points = doc["points"];
  }
  const json& tiers = doc["tiers"];
  if (!tiers.is_object()) fail(path, "tiers", "expected an object with tiers " + tier_list());
  for (const auto& [t, spec] : tiers.items()) {
    if (!is_tier(t)) fail(path, "tiers." + t, "unknown tier (expected " + tier_list() + ")");
    if (!spec.is_object()) fail(path, "tiers." + t, "expected an object");
    require_only(spec, tier_keys(), path, "tiers." + t + ".");
    if (spec.contains("parameters"))
      check_parameters(spec["parameters"], *c.protocol, path, "tiers." + t + ".parameters");
    if (spec.contains("sweep"))
      check_sweep(spec["sweep"], *c.protocol, path, "tiers." + t + ".sweep");
    if (spec.contains("points"))
      check_points(spec["points"], *c.protocol, path, "tiers." + t + ".points");
    if (spec.contains("snapshots")) {
      snapshot_request(spec["snapshots"], path + ": tiers." + t + ".snapshots");
      if (!c.protocol->snapshots)
        fail(path, "tiers." + t + ".snapshots", "protocol " + proto + " writes no snapshots");
    }
  }
  if (!tiers.contains("quick")) fail(path, "tiers.quick", "missing: every case runs in ctest");
  c.tiers = tiers;
  if (doc.contains("assumed")) {
    if (!doc["assumed"].is_array()) fail(path, "assumed", "expected a list of {key, value, why}");
    for (std::size_t i = 0; i < doc["assumed"].size(); ++i) {
      const json& a = doc["assumed"][i];
      const std::string at = "assumed[" + std::to_string(i) + "].";
      if (!a.is_object()) fail(path, at, "expected an object");
      require_only(a, assumed_keys(), path, at);
      if (short_text(a, "why", kReasonChars, path, at).empty())
        fail(path, at + "why", "needs a reason");
      finding_link(a, path, at);
      if (a.contains("calibrated_from"))
        c.calibrations.push_back(calibration(a, *c.protocol, refs, path, at));
    }
    c.assumed = doc["assumed"];
  }
  if (!doc["checks"].is_array()) fail(path, "checks", "expected a list");
  for (std::size_t i = 0; i < doc["checks"].size(); ++i) {
    const std::string at = "checks[" + std::to_string(i) + "]";
    const std::vector<json> expanded = expand_for_each(doc["checks"][i], c.sweep, path, at + ".");
    for (const json& j : expanded)
      c.checks.push_back(
          parse_check(j, at + (expanded.size() > 1 ? " " + for_each_label(j) : "") + ".", c, refs));
  }
  // Every point of every tier must resolve: bad input is refused before anything runs.
  for (const auto& [t, spec] : tiers.items()) (void)spec, resolve_points(c, t, json::object());
  return c;
}

const std::vector<std::string>& tier_names() {
  static const std::vector<std::string> names = {"quick", "nightly", "full"};
  return names;
}

bool is_tier(const std::string& name) {
  return std::find(tier_names().begin(), tier_names().end(), name) != tier_names().end();
}

std::string tier_list() {
  const auto& n = tier_names();
  std::string list;
  for (std::size_t i = 0; i < n.size(); ++i)
    list += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + n[i];
  return list;
}

Case load_case(const std::string& path, const References& refs) {
  std::ifstream in(path);
  if (!in) throw CaseError(path + ": cannot open");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    throw CaseError(path + ": not valid JSON: " + e.what());
  }
  return parse_case(doc, path, refs);
}

std::vector<json> resolve_points(const Case& c, const std::string& tier, const json& overrides) {
  if (!c.tiers.contains(tier)) fail(c.path, "tiers." + tier, "this case has no such tier");
  const json& t = c.tiers[tier];
  json sweep = c.sweep;
  if (t.contains("sweep"))
    for (const auto& [k, v] : t["sweep"].items()) sweep[k] = v;
  const json& explicit_points = t.contains("points") ? t["points"] : c.points;
  json base = json::object();
  for (const auto& s : c.protocol->parameters) base[s.key] = s.default_value;
  for (const auto& [k, v] : c.parameters.items()) base[k] = v;
  if (t.contains("parameters"))
    for (const auto& [k, v] : t["parameters"].items()) base[k] = v;
  std::vector<json> out;
  const json extra = explicit_points.empty() ? json::array({json::object()}) : explicit_points;
  for (const auto& sp : cartesian(sweep))
    for (const auto& e : extra) {
      json p = base;
      for (const auto& [k, v] : sp.items()) p[k] = v;
      for (const auto& [k, v] : e.items()) p[k] = v;
      for (const auto& [k, v] : overrides.items()) {
        if (!find_key(c.protocol->parameters, k))
          fail("--set", k, unknown_parameter(*c.protocol, k));
        p[k] = v;
      }
      for (const auto& s : c.protocol->parameters) {
        if (p[s.key].is_null())
          fail(c.path, "parameters." + s.key, "required (" + s.expected() + ": " + s.doc + ")");
        s.validate(p[s.key], c.path + ": tier " + tier + ": parameters." + s.key);
      }
      out.push_back(p);
    }
  return out;
}

double stated_tolerance(const Check& k, double reference) {
  return k.abs.value_or(0.0) + k.rel.value_or(0.0) * std::abs(reference);
}

std::optional<std::pair<double, double>> static_window(const Check& k, const References& refs) {
  if (!k.order.empty()) return std::nullopt;
  double lo = -INFINITY, hi = INFINITY;
  if (k.bounds) lo = k.bounds->first, hi = k.bounds->second;
  if ((k.rel || k.abs) && !k.reference.empty() && refs.at(k.reference).contains("value")) {
    const double r = refs.at(k.reference)["value"].get<double>();
    const double tol = stated_tolerance(k, r);
    lo = std::max(lo, r - tol), hi = std::min(hi, r + tol);
  }
  if (!std::isfinite(lo) && !std::isfinite(hi)) return std::nullopt;
  return std::make_pair(lo, hi);
}

bool point_matches(const json& point, const json& at) {
  for (const auto& [k, v] : at.items()) {
    if (!point.contains(k)) return false;
    const json& p = point[k];
    if (p.is_number() && v.is_number()) {
      if (std::abs(p.get<double>() - v.get<double>()) >
          1e-12 * std::max(1.0, std::abs(v.get<double>())))
        return false;
    } else if (p != v) {
      return false;
    }
  }
  return true;
}

}  // namespace cytosol::harness
