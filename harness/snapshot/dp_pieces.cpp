#include <limits>

#include "harness/snapshot/scene_pieces.hpp"
#include "solver/particles/neighbour_list.hpp"

namespace cytosol::harness {

vtk::PolyData dp_points(const Scene& scene, const particles::ParticleEffect& dps) {
  const World& world = scene.world;
  const PointSet& set = world.points[dps.set_index()];
  vtk::PolyData d;
  d.points = set.x;
  d.connectivity = vtk::one_vertex_per_point(set.size());
  d.point_data.push_back(vtk::vectors("velocity_um_us", set.v));
  d.point_data.push_back(vtk::vectors("force_nN", set.f));
  const double contact = 2.0 * dps.params().r_h_um;
  const particles::MinImage image(world.domain);
  std::vector<double> overlaps(set.size(), 0.0);
  if (set.size() > 1) {
    particles::NeighbourList list(contact, 0.0);
    list.update(world.domain, set.x);
    list.for_each_candidate([&](std::uint32_t i, std::uint32_t j) {
      if (image(set.x[i], set.x[j]).squaredNorm() < contact * contact) ++overlaps[i], ++overlaps[j];
    });
  }
  d.point_data.push_back(vtk::scalars("overlaps", std::move(overlaps)));
  // Nearest node, not triangle: the inner and outer F* act between DPs and nodes (Table A4),
  // so a distance below c* is a DP in the repulsion's range. All pairs: a snapshot's cost.
  std::vector<double> distance(set.size(), std::numeric_limits<double>::infinity());
  for (const MembraneEffect* m : scene.effects_of<MembraneEffect>())
    for (const Vec3& node : world.points[m->set_index()].x)
      for (std::size_t i = 0; i < set.size(); ++i)
        distance[i] = std::min(distance[i], image(set.x[i], node).norm());
  d.point_data.push_back(vtk::scalars("membrane_distance_um", std::move(distance)));
  return d;
}

}  // namespace cytosol::harness
