#pragma once
// The boundary correction of the falling-sphere viscometer (Section 5.2.2, Table 2, Figure 4).
//
// A sphere of radius R dragged by F through a fluid of viscosity eta moves at Stokes'
// v_inf = F / (6 pi eta R) in an infinite domain, slower in a cube of side L with no-slip
// walls. Stokes flow is linear, so v / v_inf depends on the geometry alone, x = R / L (the
// paper's claim, which the full tier of stokes_drag_box_sweep checks with two radii at one
// R / L). The form fitted is the start of the method-of-reflections series (Faxen; Haberman and
// Sayre for a sphere in a cylinder, 1 - 2.104 (R / R_c) + 2.089 (R / R_c)^3 - ...):
//   v / v_inf = 1 - a x + b x^3
// a is the walls' first reflection (the Oseen-tensor image, 1/L), b the next (the sphere's
// finite size, 1/L^3). The constant 1 assumes the discrete sphere's hydrodynamic radius is R;
// a drag protocol that corrects at its own R / L with an empty box of the same grid (as
// drag_in_suspension does) needs no such assumption, the fit being exact at that point.
#include <vector>

namespace cytosol::harness {

// Stokes' law (Eq. 5) in simulation units: nN, mPa s, um, um/us (= m/s).
double stokes_velocity_um_us(double force_nN, double eta_mPas, double radius_um);
double stokes_viscosity_mPas(double force_nN, double radius_um, double v_um_us);

struct BoundaryCorrection {
  double a = 0.0;
  double b = 0.0;
  int points = 0;  // how many (R / L, v / v_inf) pairs it was fitted to; one: b = 0
};

// Least squares of 1 - v / v_inf = a x - b x^3 over the pairs; a alone from a single
// distinct x. Throws std::invalid_argument for no pairs, unequal sizes, x outside (0, 1/2)
// or a non-finite ratio.
BoundaryCorrection fit_boundary_correction(const std::vector<double>& R_over_L,
                                           const std::vector<double>& v_over_v_inf);

// The first reflection with the sphere's own hydrodynamic radius: v / v_inf = s (1 - a x), where
// s = R / R_h is how much faster the discrete sphere moves than Stokes' sphere of radius R in an
// infinite domain (its friction and mesh set R_h, not R). Needs two or more distinct x; the
// same validation as fit_boundary_correction otherwise.
struct FirstReflection {
  double s = 1.0;
  double a = 0.0;
  int points = 0;
};
FirstReflection fit_first_reflection(const std::vector<double>& R_over_L,
                                     const std::vector<double>& v_over_v_inf);

// v / v_inf at x = R / L.
double velocity_ratio(const BoundaryCorrection& c, double R_over_L);
// The velocity in an infinite domain of a sphere measured at v in a box of R / L = x: v over
// the ratio. Throws std::invalid_argument where the ratio is not positive (x beyond the fit).
double corrected_velocity(const BoundaryCorrection& c, double v, double R_over_L);

}  // namespace cytosol::harness
