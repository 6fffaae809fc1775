#include "harness/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "harness/case_file.hpp"
#include "harness/checks.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/result.hpp"
#include "harness/termination.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {
namespace {

// The result is <base>.json; its checkpoints are <base>.checkpoint.json and <base>.point<i>.ckpt.
std::string result_base(const std::string& dir, const std::string& name, const std::string& tier,
                        const std::string& label) {
  return dir + "/" + name + "." + tier + (label.empty() ? "" : "." + label);
}

// The finished points of an interrupted run, checked against this run's identity and points.
json finished_points(const std::string& file, const CheckpointIdentity& id,
                     const std::vector<json>& points) {
  json j;
  try {
    std::ifstream in(file);
    j = json::parse(in);
  } catch (const json::exception&) {
    throw CheckpointError(file + ": corrupt checkpoint: not JSON");
  }
  check_checkpoint_header(j.value("header", json()), "run", id, file);
  const json done = j.value("points", json());
  if (!done.is_array() || done.size() > points.size())
    throw CheckpointError(file + ": corrupt checkpoint: \"points\" is not a list of at most " +
                          std::to_string(points.size()) + " finished points");
  for (std::size_t i = 0; i < done.size(); ++i)
    if (!done[i].is_object() || done[i].value("parameters", json()) != points[i])
      throw CheckpointError(file + ": corrupt checkpoint: finished point " + std::to_string(i) +
                            " does not have this run's parameters");
  return done;
}

// The command line's request, else the tier's; refused for a protocol that writes none.
SnapshotRequest snapshots_of(const Case& c, const RunOptions& o) {
  const json& tier = c.tiers[o.tier];
  const SnapshotRequest r =
      o.snapshots.on ? o.snapshots
      : tier.contains("snapshots")
          ? snapshot_request(tier["snapshots"], c.path + ": tiers." + o.tier + ".snapshots")
          : SnapshotRequest{};
  if (r.on && !c.protocol->snapshots)
    throw CaseError(
        (o.snapshots.on ? std::string("--snapshot-every-us") : "tiers." + o.tier + ".snapshots") +
        ": protocol " + c.protocol->name + " writes no snapshots");
  return r;
}

// The point against what its case and protocol declare: it built only effects the case names,
// wrote only declared measures (and their "_stderr") and every measure declared for every point.
void check_outcome(const Case& c, const PointOutcome& out) {
  for (const auto& e : out.cost.effects)
    if (std::find(c.effects.begin(), c.effects.end(), e) == c.effects.end())
      throw std::logic_error("protocol " + c.protocol->name + " built the effect " + e +
                             ", which the case does not name");
  const auto& declared = c.protocol->measures;
  auto find = [&](const std::string& name) {
    return std::find_if(declared.begin(), declared.end(),
                        [&](const MeasureSpec& m) { return m.name == name; });
  };
  const std::string stderr_suffix = "_stderr";
  for (const auto& [name, value] : out.measured.items()) {
    const bool is_stderr = name.ends_with(stderr_suffix);
    if (find(is_stderr ? name.substr(0, name.size() - stderr_suffix.size()) : name) ==
        declared.end())
      throw std::logic_error("protocol " + c.protocol->name + " measured the undeclared " + name);
  }
  for (const auto& m : declared)
    if (m.when.empty() && !out.measured.contains(m.name))
      throw std::logic_error("protocol " + c.protocol->name + " declares " + m.name +
                             " for every point but did not measure it");
}

// The points --only asks for, or all of them.
std::vector<json> only_matching(std::vector<json> points, const Case& c, const RunOptions& o) {
  if (o.only.empty()) return points;
  if (o.label.empty())
    throw CaseError(
        "--only runs some of the tier's points: name the result with --label NAME, so "
        "that it does not replace the whole tier's");
  for (const auto& [k, v] : o.only.items())
    if (!find_key(c.protocol->parameters, k))
      throw CaseError("--only " + k + ": " + unknown_parameter(*c.protocol, k));
  std::erase_if(points, [&](const json& p) { return !point_matches(p, o.only); });
  if (points.empty())
    throw CaseError(c.path + ": no point of tier " + o.tier + " matches --only " + o.only.dump());
  return points;
}

// SIGTERM: the finished points are in the run's checkpoint, the running point's state in its own.
int stopped_by_sigterm(const std::string& name, const std::string& where) {
  std::cerr << "cytosol: " << name << ": stopped by SIGTERM (" << where
            << "); run again with --resume to continue\n";
  return kExitTerminated;
}

}  // namespace

std::string commit_id() {
  const std::string cmd = std::string("git -C \"") + CYTOSOL_SOURCE_DIR +
                          "\" describe --always --dirty --abbrev=12 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[128];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

int run_case(const std::string& case_path, const std::string& reference_dir, const RunOptions& o) {
  Case c;
  std::vector<json> points;
  SnapshotRequest snapshots;
  std::optional<References> loaded;
  try {
    loaded.emplace(reference_dir);
    c = load_case(case_path, *loaded);
    if (o.skip_if_unknown) {
      std::string unknown;
      for (const auto& [k, v] : o.overrides.items())
        if (!find_key(c.protocol->parameters, k)) unknown += (unknown.empty() ? "" : ", ") + k;
      if (!unknown.empty()) {
        std::cout << c.name << ": not run: protocol " << c.protocol->name << " has no " << unknown
                  << "\n";
        return 0;
      }
    }
    points = only_matching(resolve_points(c, o.tier, o.overrides), c, o);
    snapshots = snapshots_of(c, o);
  } catch (const CaseError& e) {
    std::cerr << "cytosol: " << e.what() << "\n";
    return 2;
  }
  const References& refs = *loaded;
  json result = result_head(c, o.tier, commit_id(), o.overrides);
  if (!o.label.empty()) result["label"] = o.label;
  if (!o.only.empty()) result["only"] = o.only;
  const std::string base = result_base(o.out_dir, c.name, o.tier, o.label);
  const std::string run_checkpoint = base + ".checkpoint.json";
  const CheckpointIdentity run_id{c.name, fnv1a_hex(json(points).dump()),
                                  result["commit"].get<std::string>()};
  json done = json::array();
  try {
    if (o.resume && std::filesystem::exists(run_checkpoint)) {
      done = finished_points(run_checkpoint, run_id, points);
      std::fprintf(stderr, "cytosol: resuming %s: %zu of %zu points already finished\n",
                   c.name.c_str(), done.size(), points.size());
    }
  } catch (const CheckpointError& e) {
    std::cerr << "cytosol: " << e.what() << "\n";
    return 2;
  } catch (const json::exception& e) {
    std::cerr << "cytosol: " << run_checkpoint << ": corrupt checkpoint: " << e.what() << "\n";
    return 2;
  }
  std::string error;
  int code = 0;
  for (std::size_t i = done.size(); i < points.size(); ++i) {
    if (termination_requested())
      return stopped_by_sigterm(c.name, "before point " + std::to_string(i));
    Progress progress(
        c.name + " [" + std::to_string(i + 1) + "/" + std::to_string(points.size()) + "]",
        o.progress);
    const auto t0 = std::chrono::steady_clock::now();
    PointOutcome out;
    std::optional<PointCheckpoint> checkpoint;
    SnapshotSeries series(base + ".p" + std::to_string(i), snapshots);
    progress.set_snapshots(&series);
    try {
      checkpoint.emplace(base + ".point" + std::to_string(i) + ".ckpt",
                         CheckpointIdentity{c.name, fnv1a_hex(points[i].dump()),
                                            result["commit"].get<std::string>()},
                         o.checkpoint_every, o.resume);
      progress.set_checkpoint(&*checkpoint);
      out = c.protocol->run(Params(points[i], c.effects), progress);
      check_outcome(c, out);
    } catch (const CheckpointError& e) {
      std::cerr << "cytosol: " << e.what() << "\n";
      return 2;
    } catch (const Terminated& e) {
      return stopped_by_sigterm(c.name, e.what());
    } catch (const BadInput& e) {
      std::cerr << "cytosol: " << c.path << ": point " << points[i].dump() << ": " << e.what()
                << "\n";
      return 2;
    } catch (const std::invalid_argument& e) {
      std::cerr << "cytosol: " << c.path << ": point " << points[i].dump() << ": " << e.what()
                << "\n";
      return 2;
    } catch (const Unstable& e) {
      error = std::string("unstable: ") + e.what();
      code = 3;
    } catch (const std::exception& e) {
      error = std::string("error: ") + e.what();
      code = 3;
    }
    if (code) {
      std::cerr << "cytosol: " << c.name << ": " << error << "\n";
      break;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    done.push_back({{"parameters", points[i]},
                    {"measured", out.measured},
                    {"series", out.series},
                    {"effects", out.cost.effects},
                    {"cost", cost_json(wall, out.cost.steps, out.cost.fluid_node_updates,
                                       out.cost.by_effect_s)}});
    if (const std::string pvd = series.collection(); !pvd.empty())
      done.back()["snapshots"] = {{"collection", pvd}, {"moments", series.moments()}};
    write_atomically(run_checkpoint, [&](std::ostream& s) {
      s << json{{"header", checkpoint_header("run", run_id)}, {"points", done}}.dump() << "\n";
    });
    checkpoint->discard();
  }
  const auto checks = complete_result(result, c, refs, done, error, "the run stopped early");
  const std::string path = base + ".json";
  write_atomically(path, [&](std::ostream& s) { s << result.dump(1) << "\n"; });
  if (!code) std::filesystem::remove(run_checkpoint);  // every point is in the result now
  print_checks(c.name, checks);
  std::printf("%s: %s in %.1f s -> %s\n", c.name.c_str(),
              result["status"].get<std::string>().c_str(), result["cost"]["wall_s"].get<double>(),
              path.c_str());
  return code ? code : exit_code(overall(checks));
}

int compare_results(const std::string& results_dir, const std::string& cases_dir,
                    const std::string& reference_dir) {
  namespace fs = std::filesystem;
  int worst = 0;
  try {
    const References refs(reference_dir);
    for (const auto& f : fs::directory_iterator(results_dir)) {
      if (f.path().extension() != ".json") continue;
      std::ifstream in(f.path());
      json r = json::parse(in);
      const std::string case_path = cases_dir + "/" + r.at("case").get<std::string>() + ".json";
      if (!fs::exists(case_path)) {
        std::printf("%s: its case %s no longer exists\n", f.path().c_str(), case_path.c_str());
        continue;
      }
      const Case c = load_case(case_path, refs);
      auto checks = evaluate_checks(c, refs, r.at("points"));
      Status status = r.contains("error") ? Status::error : overall(checks);
      json jc = json::array();
      for (const auto& k : checks) jc.push_back(to_json(k));
      if (r["status"] != to_string(status))
        std::printf("%s: status %s -> %s\n", f.path().c_str(),
                    r["status"].get<std::string>().c_str(), to_string(status).c_str());
      r["checks"] = jc;
      r["status"] = to_string(status);
      write_atomically(f.path().string(), [&](std::ostream& s) { s << r.dump(1) << "\n"; });
      print_checks(c.name, checks);
      worst = std::max(worst, exit_code(status));
    }
  } catch (const CaseError& e) {
    std::cerr << "cytosol: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cytosol: compare: " << e.what() << "\n";
    return 2;
  }
  return worst;
}

}  // namespace cytosol::harness
