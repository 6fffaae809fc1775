#include <algorithm>

#include "harness/snapshot/scene_pieces.hpp"
#include "solver/mesh/measures.hpp"

namespace cytosol::harness {
namespace {

// The cell's nodes [first, first + n) of the membrane's point set.
template <class T>
std::span<const T> of_cell(const std::vector<T>& all, std::size_t first, std::size_t n) {
  return std::span<const T>(all).subspan(first, n);
}

vtk::PolyData cell_points(std::span<const Vec3> x, vtk::PolyData::Cells kind) {
  vtk::PolyData d;
  d.points.assign(x.begin(), x.end());
  d.kind = kind;
  return d;
}

}  // namespace

vtk::PolyData membrane_surface(const World& world, const MembraneEffect& membrane, int cell,
                               const ForceShares* shares) {
  const MembraneReference& ref = membrane.model().reference();
  const std::span<const Vec3> x = membrane.cell_positions(world, cell);
  const std::size_t set = membrane.set_index(), n = x.size(), first = std::size_t(cell) * n;
  const PointSet& points = world.points[set];
  vtk::PolyData d = cell_points(x, vtk::PolyData::Cells::polys);
  for (const Triangle& t : ref.triangles)
    d.connectivity.insert(d.connectivity.end(), t.begin(), t.end());
  d.point_data.push_back(vtk::vectors("velocity_um_us", of_cell(points.v, first, n)));
  d.point_data.push_back(vtk::vectors("force_nN", of_cell(points.f, first, n)));
  if (shares)
    for (const auto& share : shares->shares) {
      const auto f = of_cell(share.by_set[set], first, n);
      if (std::any_of(f.begin(), f.end(), [](const Vec3& v) { return !v.isZero(0); }))
        d.point_data.push_back(vtk::vectors("force_" + share.effect + "_nN", f));
    }
  std::vector<double> ratio = triangle_areas(x, ref.triangles);
  for (std::size_t t = 0; t < ratio.size(); ++t) ratio[t] /= ref.A0_um2[t];
  d.cell_data.push_back(vtk::scalars("area_ratio", std::move(ratio)));
  return d;
}

vtk::PolyData membrane_edges(const World& world, const MembraneEffect& membrane, int cell) {
  const MembraneReference& ref = membrane.model().reference();
  const std::span<const Vec3> x = membrane.cell_positions(world, cell);
  vtk::PolyData d = cell_points(x, vtk::PolyData::Cells::lines);
  std::vector<double> stretch(ref.edges.size());
  for (std::size_t e = 0; e < ref.edges.size(); ++e) {
    const EdgeWings& w = ref.edges[e];
    d.connectivity.insert(d.connectivity.end(), {w.b, w.c});
    stretch[e] = (x[w.c] - x[w.b]).norm() / ref.r0_um[e];
  }
  d.cell_data.push_back(vtk::scalars("stretch_ratio", std::move(stretch)));
  return d;
}

}  // namespace cytosol::harness
