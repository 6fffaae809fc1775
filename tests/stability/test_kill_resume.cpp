// Nothing lost: `cytosol run` is killed with SIGKILL mid-way, resumed with --resume, and
// gives the measured values and series of an uninterrupted run bit for bit (one OpenMP
// thread: the kernels are deterministic for a fixed thread count). Once inside a point
// (the scene's checkpoint) and once between the points of a sweep (the run's checkpoint).
// And in each of the two scenes of the drag in a suspension: its empty box, and the
// suspension, whose checkpoint carries the empty box's outcome (to round-off: a scene with
// DPs rebuilds its neighbour list on resume).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/stability/stability_support.hpp"

extern char** environ;

namespace cytosol::stability {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

const std::string kCytosol = CYTOSOL_EXE;
const std::string kCase = std::string(CYTOSOL_SOURCE_DIR) + "/cases/long_run_drift.json";

// Starts `cytosol run <case> --out <out> --quiet <extra>` with stderr to <out>.log.
pid_t start(const std::string& case_path, const fs::path& out, std::vector<std::string> extra) {
  fs::create_directories(out);
  std::vector<std::string> args = {kCytosol, "run",   case_path,    "--tier",
                                   "quick",  "--out", out.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  const std::string log = out.string() + ".log";
  posix_spawn_file_actions_addopen(&io, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  setenv("OMP_NUM_THREADS", "1", 1);
  EXPECT_EQ(posix_spawn(&pid, kCytosol.c_str(), &io, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&io);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int run(const std::string& case_path, const fs::path& out, std::vector<std::string> extra = {}) {
  return wait_for(start(case_path, out, std::move(extra)));
}

// Kills the run with SIGKILL as soon as `file` appears; false if the run ended first.
bool kill_when_written(pid_t pid, const fs::path& file) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < give_up) {
    if (fs::exists(file)) {
      kill(pid, SIGKILL);
      return wait_for(pid) == 128 + SIGKILL;
    }
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  wait_for(pid);
  return false;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Numbers equal to `rel` of their size, in the same JSON shape.
void expect_close(const json& a, const json& b, double rel, const std::string& where) {
  ASSERT_EQ(a.type(), b.type()) << where;
  if (a.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), rel * std::max(std::abs(x), std::abs(y)))
        << where << ": " << x << " vs " << y;
  } else if (a.is_structured()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string at = a.is_object() ? it.key() : std::to_string(it - a.begin());
      expect_close(*it, a.is_object() ? b.at(it.key()) : b.at(it - a.begin()), rel,
                   where + "/" + at);
    }
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

// rel 0: bit for bit (JSON doubles round-trip exactly, so equal dumps are equal bits).
void expect_same_points(const json& a, const json& b, double rel) {
  ASSERT_EQ(a.at("points").size(), b.at("points").size());
  for (std::size_t i = 0; i < a["points"].size(); ++i) {
    for (const char* part : {"measured", "series"}) {
      const json &x = a["points"][i][part], &y = b["points"][i][part];
      if (rel == 0)
        EXPECT_EQ(x.dump(), y.dump()) << "point " << i;
      else
        expect_close(x, y, rel, "point " + std::to_string(i) + "/" + part);
    }
  }
  EXPECT_EQ(a["status"], b["status"]);
}

class KillAndResume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cytosol-kill-resume-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // Runs `case_path` whole, then again killed as soon as `kept` (a checkpoint beside the
  // result) is written and resumed; expects the same points (to `rel`, 0: bit for bit) and
  // `resumed_says` on stderr.
  void kill_and_resume(const std::string& case_path, const std::string& kept,
                       const std::vector<std::string>& every, const std::string& resumed_says,
                       const std::string& result = "long_run_drift.quick.json", double rel = 0) {
    ASSERT_LE(run(case_path, dir_ / "whole"), 1);
    const pid_t pid = start(case_path, dir_ / "cut", every);
    ASSERT_TRUE(kill_when_written(pid, dir_ / "cut" / kept))
        << "the run ended before writing " << kept;
    ASSERT_FALSE(fs::exists(dir_ / "cut" / result));
    std::vector<std::string> resume = every;
    resume.push_back("--resume");
    ASSERT_LE(run(case_path, dir_ / "cut", resume), 1);
    const std::string log = read_text(dir_ / "cut.log");
    EXPECT_NE(log.find(resumed_says), std::string::npos) << log;
    expect_same_points(read_json(dir_ / "whole" / result), read_json(dir_ / "cut" / result), rel);
    EXPECT_FALSE(fs::exists(dir_ / "cut" / kept));
  }
  fs::path dir_;
};

TEST_F(KillAndResume, InsideAPointGivesTheUninterruptedResultBitForBit) {
  kill_and_resume(kCase, "long_run_drift.quick.point0.ckpt", {"--checkpoint-every-steps", "2000"},
                  "resuming from");
}

TEST_F(KillAndResume, BetweenPointsSkipsTheFinishedOnes) {
  // The same case as a sweep of three short points, no in-point checkpoints.
  json c = read_json(kCase);
  c["tiers"]["quick"] = {{"parameters", {{"steps", 3000}, {"sample_every", 500}}},
                         {"sweep", {{"launch_velocity_mm_s", {5.0, 10.0, 20.0}}}}};
  fs::create_directories(dir_);
  const std::string sweep = (dir_ / "long_run_drift.json").string();
  std::ofstream(sweep) << c.dump(1);
  kill_and_resume(sweep, "long_run_drift.quick.checkpoint.json", {"--checkpoint-every-s", "0"},
                  "points already finished");
}

// drag_in_suspension in a 12 um box (1,534 DPs): an empty box of 300 steps, then 600 in
// the suspension. Written beside the test's output, named as the case. Resumed in the
// suspension, its DPs' neighbour list is rebuilt, so the run continues to round-off, not
// bit for bit (docs/solver.md): kDragRel.
constexpr double kDragRel = 1e-9;
std::string tiny_drag_case(const fs::path& dir) {
  json c = read_json(std::string(CYTOSOL_SOURCE_DIR) + "/cases/drag_in_suspension.json");
  c["tiers"]["quick"] = {{"parameters",
                          {{"box_um", 12},
                           {"warmup_steps", 200},
                           {"average_steps", 400},
                           {"sample_every", 50},
                           {"blocks", 4},
                           {"min_steps", 300},
                           {"max_steps", 300},
                           {"check_every", 100}}},
                         {"sweep", {{"phi", {0.5}}}}};
  fs::create_directories(dir);
  const std::string path = (dir / "drag_in_suspension.json").string();
  std::ofstream(path) << c.dump(1);
  return path;
}

TEST_F(KillAndResume, DragKilledInItsEmptyBoxGivesTheUninterruptedResult) {
  // The first save, at step 100, is the empty box's.
  kill_and_resume(tiny_drag_case(dir_), "drag_in_suspension.quick.point0.ckpt",
                  {"--checkpoint-every-steps", "100"}, "(empty_box)",
                  "drag_in_suspension.quick.json");
}

TEST_F(KillAndResume, DragKilledInTheSuspensionResumesWithTheEmptyBoxsOutcome) {
  // The empty box's 300 steps never reach a save; the first is the suspension's, at step 400.
  kill_and_resume(tiny_drag_case(dir_), "drag_in_suspension.quick.point0.ckpt",
                  {"--checkpoint-every-steps", "400"}, "(suspension)",
                  "drag_in_suspension.quick.json", kDragRel);
}

// SIGTERM, what a batch system sends before a time limit or a preemption: with no interval set,
// the run saves its point's checkpoint at the next loop boundary, writes no result and exits 4;
// --resume then gives the uninterrupted result bit for bit.
TEST_F(KillAndResume, SigtermSavesTheCheckpointAndExitsFour) {
  const std::vector<std::string> longer = {
      "--set", "steps=20000", "--set", "sample_every=500", "--checkpoint-every-s", "0"};
  ASSERT_LE(run(kCase, dir_ / "whole", longer), 1);
  const pid_t pid = start(kCase, dir_ / "cut", longer);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // inside its 20,000 steps
  kill(pid, SIGTERM);
  ASSERT_EQ(wait_for(pid), 4) << read_text(dir_ / "cut.log");
  EXPECT_TRUE(fs::exists(dir_ / "cut" / "long_run_drift.quick.point0.ckpt"));
  EXPECT_FALSE(fs::exists(dir_ / "cut" / "long_run_drift.quick.json"));
  std::vector<std::string> resume = longer;
  resume.push_back("--resume");
  ASSERT_LE(run(kCase, dir_ / "cut", resume), 1);
  const std::string log = read_text(dir_ / "cut.log");
  EXPECT_NE(log.find("stopped by SIGTERM"), std::string::npos) << log;
  EXPECT_NE(log.find("resuming from"), std::string::npos) << log;
  expect_same_points(read_json(dir_ / "whole" / "long_run_drift.quick.json"),
                     read_json(dir_ / "cut" / "long_run_drift.quick.json"), 0);
}

TEST_F(KillAndResume, AForeignCheckpointIsRefusedWithExitTwo) {
  const std::vector<std::string> every = {"--checkpoint-every-steps", "2000"};
  const pid_t pid = start(kCase, dir_ / "cut", every);
  ASSERT_TRUE(kill_when_written(pid, dir_ / "cut" / "long_run_drift.quick.point0.ckpt"));
  std::vector<std::string> other = every;
  for (const char* a : {"--resume", "--set", "launch_velocity_mm_s=11"}) other.push_back(a);
  EXPECT_EQ(run(kCase, dir_ / "cut", other), 2);
  EXPECT_NE(read_text(dir_ / "cut.log").find("parameters_hash"), std::string::npos)
      << read_text(dir_ / "cut.log");
}

}  // namespace
}  // namespace cytosol::stability
