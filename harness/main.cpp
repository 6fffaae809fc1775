// cytosol: cases in, measurements and checks out.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "harness/case_file.hpp"
#include "harness/docs.hpp"
#include "harness/merge.hpp"
#include "harness/mesh_command.hpp"
#include "harness/plan/plan.hpp"
#include "harness/runner.hpp"
#include "harness/termination.hpp"

namespace {
namespace fs = std::filesystem;
using namespace cytosol::harness;

const std::string kSource = CYTOSOL_SOURCE_DIR;

int usage() {
  std::cerr
      << "usage:\n"
         "  cytosol list [CASES_DIR]\n"
         "  cytosol validate CASE.json...\n"
         "  cytosol run CASE.json [--tier quick|nightly|full] [--out DIR] [--set key=value]... "
         "[--label NAME]\n"
         "              [--only key=value]... [--skip-if-unknown] [--quiet] [--resume]\n"
         "              [--checkpoint-every-s S] [--checkpoint-every-steps N]\n"
         "              [--snapshot-every-us T] [--snapshot-fluid box|none|slab_z|...]\n"
         "  cytosol compare RESULTS_DIR [--cases DIR]\n"
         "  cytosol plan [CASE.json...] --tier quick|nightly|full [--set key=value]... [--rates "
         "FILE] [--json]\n"
         "  cytosol merge PARTS_DIR --out FILE.json|DIR [--cases DIR]\n"
         "  cytosol mesh sphere|rbc [--nodes N] [--radius R_um] --out FILE\n"
         "  cytosol schema        (the case format's key tables, for docs/cases.md)\n";
  return 2;
}

std::vector<fs::path> case_files(const std::string& dir) {
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().extension() == ".json") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  return files;
}

int list(const std::string& dir) {
  const References refs(kSource + "/reference");
  int code = 0;
  for (const auto& f : case_files(dir)) {
    try {
      const Case c = load_case(f.string(), refs);
      std::cout << c.name << "  [" << c.protocol->name << "]  tiers:";
      for (const auto& [t, spec] : c.tiers.items()) {
        (void)spec;
        std::cout << " " << t << " (" << resolve_points(c, t, json::object()).size() << " points)";
      }
      std::cout << "\n    " << c.title << " — " << c.source << "\n";
    } catch (const CaseError& e) {
      std::cout << f.stem().string() << "  INVALID: " << e.what() << "\n";
      code = 2;
    }
  }
  return code;
}

int validate(const std::vector<std::string>& paths) {
  const References refs(kSource + "/reference");
  int code = 0;
  for (const auto& p : paths) {
    try {
      const Case c = load_case(p, refs);
      std::size_t n = 0;
      for (const auto& [t, spec] : c.tiers.items())
        (void)spec, n += resolve_points(c, t, json::object()).size();
      std::cout << p << ": valid (" << c.checks.size() << " checks, " << n
                << " points over all tiers)\n";
    } catch (const CaseError& e) {
      std::cerr << "cytosol: " << e.what() << "\n";
      code = 2;
    }
  }
  return code;
}

// --set and --only key=value: the value is read as JSON (numbers, true/false), else as a string.
json parse_value(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::exception&) {
    return text;
  }
}

// The value after option args[i], stepping i past it.
std::string value_after(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) throw CaseError(args[i] + ": expected a value after it");
  return args[++i];
}

std::string tier_option(const std::string& tier) {
  if (!is_tier(tier)) throw CaseError("--tier: expected " + tier_list() + ", got " + tier);
  return tier;
}

// --set or --only key=value into `into`.
void put_key_value(const std::string& option, const std::string& kv, json& into) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError(option + " " + kv + ": expected key=value");
  into[kv.substr(0, eq)] = parse_value(kv.substr(eq + 1));
}

// A number >= 0 for an interval option (checkpoints, snapshots); `zero` says what 0 means.
double interval_option(const std::string& option, const std::string& text,
                       const std::string& zero = "off") {
  double v = -1;
  try {
    std::size_t used = 0;
    v = std::stod(text, &used);
    if (used != text.size()) v = -1;
  } catch (const std::exception&) {
  }
  if (!(v >= 0) || !std::isfinite(v))
    throw CaseError(option + ": expected a number >= 0 (0: " + zero + "), got '" + text + "'");
  return v;
}

int run(const std::vector<std::string>& args) {
  RunOptions o;
  std::string path;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&] { return value_after(args, i); };
    if (a == "--tier") {
      o.tier = tier_option(next());
    } else if (a == "--out") {
      o.out_dir = next();
    } else if (a == "--label") {
      o.label = next();
    } else if (a == "--skip-if-unknown") {
      o.skip_if_unknown = true;
    } else if (a == "--quiet") {
      o.progress = false;
    } else if (a == "--resume") {
      o.resume = true;
    } else if (a == "--checkpoint-every-s") {
      o.checkpoint_every.wall_s = interval_option(a, next());
    } else if (a == "--checkpoint-every-steps") {
      const double n = interval_option(a, next());
      if (n != std::floor(n) || n > 1e15)
        throw CaseError(a + ": expected a whole number of steps, got " + args[i]);
      o.checkpoint_every.steps = static_cast<std::int64_t>(n);
    } else if (a == "--snapshot-every-us") {
      o.snapshots.on = true;
      o.snapshots.every_us = interval_option(a, next(), "the protocol's moments alone");
    } else if (a == "--snapshot-fluid") {
      o.snapshots.on = true;
      o.snapshots.fluid = cytosol::harness::fluid_view(next(), a);
    } else if (a == "--set" || a == "--only") {
      put_key_value(a, next(), a == "--set" ? o.overrides : o.only);
    } else if (path.empty() && a.rfind("--", 0) != 0) {
      path = a;
    } else {
      throw CaseError(a + ": unknown option");
    }
  }
  if (path.empty()) return usage();
  stop_at_checkpoint_on_sigterm();
  return run_case(path, kSource + "/reference", o);
}

// `cytosol plan`: exit 0 within the tier's budget (or it has none), 1 over it, 2 bad input.
int plan(const std::vector<std::string>& args) {
  std::vector<std::string> cases;
  std::string tier, rates = kSource + "/bench/rates.json";
  bool as_json = false;
  json overrides = json::object();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&] { return value_after(args, i); };
    if (a == "--tier") {
      tier = tier_option(next());
    } else if (a == "--rates") {
      rates = next();
    } else if (a == "--json") {
      as_json = true;
    } else if (a == "--set") {
      put_key_value(a, next(), overrides);
    } else if (a.rfind("--", 0) != 0) {
      cases.push_back(a);
    } else {
      throw CaseError(a + ": unknown option");
    }
  }
  if (tier.empty()) throw CaseError("plan: --tier " + tier_list() + " is required");
  if (cases.empty())
    for (const auto& f : case_files(kSource + "/cases")) cases.push_back(f.string());
  const TierPlan p =
      plan_tier(cases, tier, overrides, load_rates(rates), References(kSource + "/reference"));
  if (as_json)
    std::cout << to_json(p).dump(1) << "\n";
  else
    print_plan(p, std::cout);
  return p.over_budget() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage();
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "list") return list(args.empty() ? kSource + "/cases" : args[0]);
    if (cmd == "validate") return args.empty() ? usage() : validate(args);
    if (cmd == "run") return run(args);
    if (cmd == "mesh") return mesh_command(args, std::cout, std::cerr);
    if (cmd == "schema") {
      std::cout << case_format_markdown();
      return 0;
    }
    if (cmd == "plan") return plan(args);
    if (cmd == "merge") {
      if (args.size() < 3 || args[1] != "--out") return usage();
      std::string cases = kSource + "/cases";
      if (args.size() == 5 && args[3] == "--cases")
        cases = args[4];
      else if (args.size() != 3)
        return usage();
      return merge_results(args[0], args[2], cases, kSource + "/reference");
    }
    if (cmd == "compare") {
      if (args.empty()) return usage();
      std::string cases = kSource + "/cases";
      if (args.size() == 3 && args[1] == "--cases") cases = args[2];
      return compare_results(args[0], cases, kSource + "/reference");
    }
  } catch (const CaseError& e) {
    std::cerr << "cytosol: " << e.what() << "\n";
    return 2;
  }
  return usage();
}
