#pragma once
// DP-wall repulsion at the box faces of the bounded (non-periodic) axes: a soft sphere of
// the distance from the DP centre to each face plane, pushing into the box.
//
// Default (`mirror_wall`): the wall acts on a DP as its mirror image would, F_wall(d) =
// F_pair(2 d), i.e. a_wall = a / 2^(n+1), n_wall = n, cutoff = c / 2 = r_h: a DP touches the
// wall when its surface does, as two DPs touch at 2 r_h. The paper does not give its wall.
// A centre on or beyond a face feels the force at 1e-6 cutoff, so it is pushed back, finitely.
#include <cstddef>
#include <span>

#include "solver/core/domain.hpp"
#include "solver/particles/soft_sphere.hpp"

namespace cytosol::particles {

SoftSphereParams mirror_wall(const SoftSphereParams& pair);

class WallRepulsion {
 public:
  explicit WallRepulsion(const SoftSphereParams& p) : force_(p) {}
  const SoftSphere& force() const { return force_; }
  // Adds the wall forces to f. Returns how many points lie on or beyond a face.
  std::size_t add(const Domain& domain, std::span<const Vec3> x, std::span<Vec3> f) const;

 private:
  SoftSphere force_;
};

}  // namespace cytosol::particles
