#include "harness/snapshot/scene_pieces.hpp"

namespace cytosol::harness {

vtk::ImageData fluid_image(const Fluid& fluid, const LatticeUnits& units, FluidView view) {
  const auto& n = fluid.params().n;
  vtk::ImageData d;
  d.origin = Vec3::Constant(0.5 * units.agrid_um);
  d.spacing = units.agrid_um;
  d.hi = {n[0] - 1, n[1] - 1, n[2] - 1};
  if (view.kind == FluidView::Kind::slab) d.lo[view.axis] = d.hi[view.axis] = n[view.axis] / 2;
  vtk::DataArray u{"velocity_um_us", 3, {}, true}, rho{"density_pg_um3", 1, {}, true};
  for (int k = d.lo[2]; k <= d.hi[2]; ++k)
    for (int j = d.lo[1]; j <= d.hi[1]; ++j)
      for (int i = d.lo[0]; i <= d.hi[0]; ++i) {
        const Vec3 v = fluid.velocity(i, j, k) * units.velocity_from_lattice(1.0);
        u.values.insert(u.values.end(), v.data(), v.data() + 3);
        rho.values.push_back(fluid.density(i, j, k) * units.rho_pg_um3);
      }
  d.point_data = {std::move(u), std::move(rho)};
  return d;
}

}  // namespace cytosol::harness
