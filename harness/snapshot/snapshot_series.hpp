#pragma once
// The snapshots of one point (issue 34): the scene's state in VTK XML at the times a run asks
// for and at the moments its protocol names, one .pvd collection per point so that ParaView
// opens the point as an animation; and, whether asked or not, the watchdog's last picture.
//
//   <base>.pvd                 the collection: time (us) -> the pieces below
//   <base>/<piece>.<step>.vt?  cell<k>.vtp, cell<k>_edges.vtp, dps.vtp, fluid.vti
//   <base>.unstable.pvd        the step the watchdog stopped the run at
//
// Every file is written whole or not at all. Unasked, the series names no step to the scene,
// which then pays one integer comparison per step.
#include <set>
#include <string>
#include <vector>

#include "harness/schema.hpp"
#include "harness/snapshot/scene_pieces.hpp"
#include "solver/scene/scene_observer.hpp"

namespace cytosol::harness {

// What a run asks of its points: `cytosol run --snapshot-every-us T` or a tier's "snapshots".
struct SnapshotRequest {
  bool on = false;
  double every_us = 0;  // 0: the protocol's moments alone
  FluidView fluid;
};
// A tier's "snapshots" object ({"every_us": T, "fluid": "box"}); throws CaseError naming
// `where` and the key with what was expected.
SnapshotRequest snapshot_request(const json& j, const std::string& where);
// "box", "none", "slab_x", "slab_y" or "slab_z"; throws CaseError naming `where` otherwise.
FluidView fluid_view(const std::string& word, const std::string& where);

class SnapshotSeries final : public SceneObserver {
 public:
  // `base`: the point's path without extension (results/<case>.<tier>.p<i>); empty: inert.
  SnapshotSeries(std::string base, SnapshotRequest request)
      : base_(std::move(base)), request_(request) {}
  // Watches `scene` from now on (its first snapshot, when asked); `units` turn the lattice's
  // fields into um/us and pg/um^3. The series must outlive the scene's runs.
  void watch(Scene& scene, const LatticeUnits& units);
  // A moment of the protocol (the end of the stretch): a snapshot now when asked, named in
  // moments() with its time.
  void moment(const Scene& scene, const std::string& name);

  // The collection's file name beside the result, empty when nothing was written, and the
  // protocol's moments: name -> time in us.
  std::string collection() const;
  const json& moments() const { return moments_; }

  std::int64_t next_step(const Scene& scene) const override;
  void observe(const Scene& scene, ForceShares shares) override;
  std::string unstable(const Scene& scene) override;

 private:
  std::int64_t every_steps(const Scene& scene) const;
  // Writes the pieces of the scene's step and returns their collection entries.
  std::vector<vtk::CollectionEntry> write_pieces(const Scene& scene) const;
  void take(const Scene& scene);

  std::string base_;
  SnapshotRequest request_;
  std::optional<LatticeUnits> units_;
  ForceShares last_;  // of the last observed step
  std::vector<vtk::CollectionEntry> entries_;
  std::set<std::int64_t> taken_;  // steps in the collection
  json moments_ = json::object();
};

}  // namespace cytosol::harness
