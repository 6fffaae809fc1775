#pragma once
// Two diagnostics of the DP suspension around the dragged sphere (drag_in_suspension), for
// when the falling-sphere viscometer reads below the plates' with the same DPs:
//  - the DPs' lag behind the fluid they sit in. Near the sphere the flow varies over a sphere
//    radius; DPs coupled to the fluid by a weak friction slip through it over the Brinkman
//    length sqrt(eta / (n gamma)) and then carry less of the stress than in a uniform shear.
//  - the DP density against the distance from the surface. The outer F*_soft keeps DP
//    centres beyond R + c*, so a DP-poor layer of plain fluid lines the sphere.
#include <vector>

#include "solver/core/points.hpp"
#include "solver/fluid/fluid.hpp"
#include "solver/units/units.hpp"

namespace cytosol::harness {

// 1 - sum_i v_x,i / sum_i u_x(x_i) over the DPs whose centres lie within shell_um of the
// sphere's surface, u the fluid's velocity at each DP as the coupling reads it. 0: they move
// with the fluid along the drag; 1: they stand in it. NaN when no DP is in the shell or the
// fluid there does not move along x.
double dp_lag_near_sphere(const Fluid& fluid, const LatticeUnits& units, const PointSet& dps,
                          const Vec3& centre_um, double radius_um, double shell_um);

// DP centres per volume in shells [R + i dr, R + (i + 1) dr), i < bins, over n_mean_per_um3.
// Throws std::invalid_argument for dr_um <= 0, bins < 1 or n_mean_per_um3 <= 0.
std::vector<double> dp_density_near_sphere(const PointSet& dps, const Vec3& centre_um,
                                           double radius_um, double dr_um, int bins,
                                           double n_mean_per_um3);

}  // namespace cytosol::harness
