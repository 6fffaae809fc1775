#include "harness/checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "harness/io/atomic_file.hpp"
#include "harness/termination.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {
namespace {

constexpr const char* kMagic = "cytosol-checkpoint";
constexpr int kFormat = 1;

void expect_equal(const json& header, const char* key, const json& expected,
                  const std::string& file) {
  const json got = header.contains(key) ? header[key] : json();
  if (got != expected)
    throw CheckpointError(file + ": checkpoint " + key + " is " + got.dump() + ", expected " +
                          expected.dump() + " (delete the checkpoint or run without --resume)");
}

}  // namespace

std::string fnv1a_hex(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

json checkpoint_header(std::string_view kind, const CheckpointIdentity& id) {
  return {{"magic", kMagic},
          {"format", kFormat},
          {"kind", kind},
          {"case", id.case_name},
          {"parameters_hash", id.parameters_hash},
          {"commit", id.commit}};
}

void check_checkpoint_header(const json& header, std::string_view kind,
                             const CheckpointIdentity& id, const std::string& file) {
  if (!header.is_object() || header.value("magic", json()) != kMagic)
    throw CheckpointError(file + ": not a cytosol checkpoint (no \"magic\": \"" + kMagic + "\")");
  const json expected = checkpoint_header(kind, id);
  for (const char* key : {"format", "kind", "case", "parameters_hash", "commit"})
    expect_equal(header, key, expected[key], file);
}

PointCheckpoint::PointCheckpoint(std::string path, CheckpointIdentity id, CheckpointInterval every,
                                 bool resume)
    : path_(std::move(path)), id_(std::move(id)), every_(every) {
  if (!resume || !std::filesystem::exists(path_)) return;
  std::ifstream in(path_, std::ios::binary);
  std::string line;
  std::getline(in, line);
  json header;
  try {
    header = json::parse(line);
  } catch (const json::exception&) {
    throw CheckpointError(path_ +
                          ": not a cytosol checkpoint (its first line is not a JSON header)");
  }
  check_checkpoint_header(header, "point", id_, path_);
  pending_scene_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const json size = header.value("scene_bytes", json()), hash = header.value("scene_hash", json());
  if (!size.is_number_unsigned() || size.get<std::size_t>() != pending_scene_.size() ||
      hash != fnv1a_hex(pending_scene_))
    throw CheckpointError(path_ +
                          ": corrupt checkpoint: the scene state does not match its header's " +
                          "size and hash (truncated or changed after writing)");
  if (!header.value("stage", json()).is_string() || !header.contains("loop"))
    throw CheckpointError(path_ + ": corrupt checkpoint: the header has no stage or loop state");
  pending_stage_ = header["stage"].get<std::string>();
  pending_loop_ = header["loop"];
}

json PointCheckpoint::resume(Scene& scene, std::string_view stage) {
  if (pending_stage_.empty() || pending_stage_ != stage) return {};
  std::istringstream in(pending_scene_);
  try {
    scene.load_state(in);
  } catch (const std::runtime_error& e) {
    throw CheckpointError(path_ + ": " + e.what());
  }
  std::fprintf(stderr, "  resuming from %s at step %lld (%s)\n", path_.c_str(),
               static_cast<long long>(scene.world.step), pending_stage_.c_str());
  last_save_step_ = scene.world.step;
  pending_stage_.clear();
  pending_scene_.clear();
  return std::move(pending_loop_);
}

void PointCheckpoint::boundary(const Scene& scene, std::string_view stage, const json& loop_state) {
  if (path_.empty()) return;
  const auto now = Clock::now();
  // A protocol's next scene (drag_in_suspension's, after its empty box) counts from its step 0.
  const std::int64_t since =
      scene.world.step >= last_save_step_ ? scene.world.step - last_save_step_ : scene.world.step;
  const bool by_steps = every_.steps > 0 && since >= every_.steps;
  const bool by_wall =
      every_.wall_s > 0 && std::chrono::duration<double>(now - last_save_).count() >= every_.wall_s;
  const bool terminated = termination_requested();
  if (!by_steps && !by_wall && !terminated) return;
  std::ostringstream state;
  scene.save_state(state);
  const std::string bytes = std::move(state).str();
  json header = checkpoint_header("point", id_);
  header["stage"] = stage;
  header["step"] = scene.world.step;
  header["loop"] = loop_state;
  header["scene_bytes"] = bytes.size();
  header["scene_hash"] = fnv1a_hex(bytes);
  write_atomically(path_, [&](std::ostream& out) { out << header.dump() << '\n' << bytes; });
  last_save_ = now;
  last_save_step_ = scene.world.step;
  ++saves_;
  if (terminated)
    throw Terminated("SIGTERM: checkpoint " + path_ + " saved at step " +
                     std::to_string(scene.world.step));
}

void PointCheckpoint::discard() {
  if (!path_.empty()) std::filesystem::remove(path_);
}

}  // namespace cytosol::harness
