#include "harness/snapshot/snapshot_series.hpp"

#include <cmath>
#include <filesystem>

#include "harness/io/atomic_file.hpp"
#include "solver/fluid/fluid_effect.hpp"

namespace cytosol::harness {
namespace {

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

void write_collection(const std::string& path, const std::vector<vtk::CollectionEntry>& entries) {
  write_atomically(path, [&](std::ostream& s) { vtk::write(s, entries); });
}

}  // namespace

FluidView fluid_view(const std::string& word, const std::string& where) {
  if (word == "box") return {FluidView::Kind::box};
  if (word == "none") return {FluidView::Kind::none};
  if (word == "slab_x" || word == "slab_y" || word == "slab_z")
    return {FluidView::Kind::slab, word[5] - 'x'};
  throw CaseError(where + ": expected box, none, slab_x, slab_y or slab_z, got \"" + word + "\"");
}

SnapshotRequest snapshot_request(const json& j, const std::string& where) {
  if (!j.is_object())
    throw CaseError(where + ": expected an object {\"every_us\": T, \"fluid\": ...}");
  SnapshotRequest r;
  r.on = true;
  for (const auto& [k, v] : j.items()) {
    if (k == "every_us") {
      if (!v.is_number() || !(v.get<double>() >= 0) || !std::isfinite(v.get<double>()))
        throw CaseError(
            where + ".every_us: expected a number >= 0 (0: the protocol's moments alone), got " +
            v.dump());
      r.every_us = v.get<double>();
    } else if (k == "fluid") {
      if (!v.is_string()) throw CaseError(where + ".fluid: expected a string, got " + v.dump());
      r.fluid = fluid_view(v.get<std::string>(), where + ".fluid");
    } else {
      throw CaseError(where + "." + k + ": unknown key (expected every_us, fluid)");
    }
  }
  return r;
}

void SnapshotSeries::watch(Scene& scene, const LatticeUnits& units) {
  if (base_.empty()) return;  // the inert series of a run without a runner
  units_ = units;
  scene.observe_with(this);
  if (request_.on) take(scene);
}

void SnapshotSeries::moment(const Scene& scene, const std::string& name) {
  if (!request_.on) return;
  moments_[name] = scene.world.time_us();
  take(scene);
}

std::string SnapshotSeries::collection() const {
  return entries_.empty() ? "" : file_name(base_) + ".pvd";
}

std::int64_t SnapshotSeries::every_steps(const Scene& scene) const {
  return request_.every_us > 0
             ? std::max<std::int64_t>(1, std::llround(request_.every_us / scene.world.dt_us))
             : kNever;
}

// The next periodic snapshot, and before it each watchdog step: the last picture and the
// protocol's moments (taken at its probes, which fall on watchdog steps) then carry the
// forces by effect.
std::int64_t SnapshotSeries::next_step(const Scene& scene) const {
  if (!request_.on) return kNever;
  auto next_multiple = [&](std::int64_t every) {
    return every == kNever || every <= 0 ? kNever : (scene.world.step / every + 1) * every;
  };
  return std::min(next_multiple(every_steps(scene)), next_multiple(scene.watch_every));
}

void SnapshotSeries::observe(const Scene& scene, ForceShares shares) {
  last_ = std::move(shares);
  if (const std::int64_t every = every_steps(scene);
      every != kNever && scene.world.step % every == 0)
    take(scene);
}

void SnapshotSeries::take(const Scene& scene) {
  if (!taken_.insert(scene.world.step).second) return;
  const auto pieces = write_pieces(scene);
  entries_.insert(entries_.end(), pieces.begin(), pieces.end());
  write_collection(base_ + ".pvd", entries_);
}

std::string SnapshotSeries::unstable(const Scene& scene) {
  try {
    const std::string path = base_ + ".unstable.pvd";
    write_collection(path, write_pieces(scene));
    return "; the last picture: " + path + " (step " + std::to_string(scene.world.step) + ")";
  } catch (const std::exception& e) {
    return std::string("; no last picture: ") + e.what();
  }
}

std::vector<vtk::CollectionEntry> SnapshotSeries::write_pieces(const Scene& scene) const {
  const std::string dir = file_name(base_), step = std::to_string(scene.world.step);
  std::filesystem::create_directories(base_);
  std::vector<vtk::CollectionEntry> entries;
  const double t = scene.world.time_us();
  auto put = [&](const std::string& name, const char* ext, const auto& data) {
    const std::string file = name + "." + step + ext;
    write_atomically(base_ + "/" + file, [&](std::ostream& s) { vtk::write(s, data); });
    entries.push_back({t, int(entries.size()), name, dir + "/" + file});
  };
  int k = 0;
  const ForceShares* shares = last_.step == scene.world.step ? &last_ : nullptr;
  for (const MembraneEffect* m : scene.effects_of<MembraneEffect>())
    for (int c = 0; c < m->cells(); ++c, ++k) {
      put("cell" + std::to_string(k), ".vtp", membrane_surface(scene.world, *m, c, shares));
      put("cell" + std::to_string(k) + "_edges", ".vtp", membrane_edges(scene.world, *m, c));
    }
  const auto dps = scene.effects_of<particles::ParticleEffect>();
  for (std::size_t i = 0; i < dps.size(); ++i)
    put(dps.size() == 1 ? "dps" : "dps" + std::to_string(i), ".vtp", dp_points(scene, *dps[i]));
  if (request_.fluid.kind != FluidView::Kind::none && units_)
    for (const FluidEffect* f : scene.effects_of<FluidEffect>())
      put("fluid", ".vti", fluid_image(f->fluid(), *units_, request_.fluid));
  return entries;
}

}  // namespace cytosol::harness
