#pragma once
// The state of a scene as VTK data, one piece per thing a modeller looks at: each cell's
// membrane (surface and edges), the DPs, the fluid. Simulation units throughout (um, us,
// nN, pg); array names carry them.
#include <optional>

#include "harness/snapshot/vtk_xml.hpp"
#include "solver/fluid/fluid.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/particles/particle_effect.hpp"
#include "solver/scene/scene.hpp"
#include "solver/units/units.hpp"

namespace cytosol::harness {

// Cell `cell` of `membrane` as triangles. Point data: velocity_um_us, force_nN (the total of
// the step) and force_<effect>_nN, each effect's share of this step from `shares` (null: the
// total alone) where the effect acts on the cell; cell data: area_ratio, A / A0 of each triangle.
vtk::PolyData membrane_surface(const World& world, const MembraneEffect& membrane, int cell,
                               const ForceShares* shares);
// The same cell's edges as lines, cell data stretch_ratio L / L0 (what the watchdog's
// strain_limit bounds).
vtk::PolyData membrane_edges(const World& world, const MembraneEffect& membrane, int cell);

// The DPs as vertices. Point data: velocity_um_us, force_nN, overlaps (other DPs closer than
// 2 r_h: Table 3's pairs, per DP) and membrane_distance_um (to the nearest membrane node of
// any cell, minimum image; infinite without cells).
vtk::PolyData dp_points(const Scene& scene, const particles::ParticleEffect& dps);

// Which nodes of the lattice a snapshot holds: all, or the layer of nodes through the box's
// centre normal to one axis.
struct FluidView {
  enum class Kind { none, box, slab } kind = Kind::box;
  int axis = 2;
};
// Point data velocity_um_us and density_pg_um3 on the lattice's nodes (at (i + 1/2) agrid).
vtk::ImageData fluid_image(const Fluid& fluid, const LatticeUnits& units, FluidView view);

}  // namespace cytosol::harness
