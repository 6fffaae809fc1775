#pragma once
// What looks at a scene while it runs without changing it (the snapshots of
// harness/snapshot): the scene calls it after the steps it names, with each effect's
// share of the points' forces of that step, and when the watchdog stops the run.
// A scene without an observer, or with one that names no step, pays one integer
// comparison per step.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "solver/core/vec.hpp"

namespace cytosol {

class Scene;
struct World;

// Each effect's share of the forces of one step, point set by point set: what the
// effect's add_forces added to world.points[s].f. Kept only for observed steps.
struct ForceShares {
  struct Share {
    std::string effect;
    std::vector<std::vector<Vec3>> by_set;  // nN, one array per point set
  };
  std::int64_t step = -1;  // world.step once the step was done
  std::vector<Share> shares;

  // Called around each effect's add_forces: the difference is its share.
  void before(const World& world);
  void after(std::string effect, const World& world);

 private:
  std::vector<std::vector<Vec3>> before_;
};

class SceneObserver {
 public:
  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
  virtual ~SceneObserver() = default;
  // The next step (world.step once it is done) to be called after; kNever: none.
  virtual std::int64_t next_step(const Scene& scene) const = 0;
  // After that step, with its force shares.
  virtual void observe(const Scene& scene, ForceShares shares) = 0;
  // The watchdog stopped the run at this step: what to add to its message (the last
  // picture's file), written before the Unstable is thrown.
  virtual std::string unstable(const Scene& scene) = 0;
};

}  // namespace cytosol
