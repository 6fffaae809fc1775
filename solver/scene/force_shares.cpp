#include "solver/scene/scene_observer.hpp"
#include "solver/scene/world.hpp"

namespace cytosol {

void ForceShares::before(const World& world) {
  before_.resize(world.points.size());
  for (std::size_t s = 0; s < world.points.size(); ++s) before_[s] = world.points[s].f;
}

void ForceShares::after(std::string effect, const World& world) {
  Share share{std::move(effect), before_};
  for (std::size_t s = 0; s < world.points.size(); ++s)
    for (std::size_t i = 0; i < share.by_set[s].size(); ++i)
      share.by_set[s][i] = world.points[s].f[i] - share.by_set[s][i];
  shares.push_back(std::move(share));
}

}  // namespace cytosol
