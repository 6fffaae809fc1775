#pragma once
// Coefficients of the OIF membrane (ESPResSo 4.2's object-in-fluid model), simulation units
// (um, us, 1e-15 kg: force nN, energy nN um = 1e-15 J). A term whose coefficient is 0 is skipped.
namespace cytosol {

// The local-area force. oif: ESPResSo's centroid form, the paper's (area_forces.hpp), not the
// gradient of an energy. gradient: -grad of (k_al / 4)(A - A0)^2 / A0 per triangle, Fedosov's
// local-area energy with k_d = k_al / 2 (beyond the paper): on an equilateral triangle the oif
// force times A / A0, so the two agree near rest. On a compressed sliver the oif force points
// along the long edge and stretches it without restoring the area; the gradient points along
// the altitudes and does. hybrid: oif where a triangle is dilated (A >= A0), the gradient where
// it is compressed; continuous, since both vanish at A = A0 (beyond the paper).
enum class LocalAreaForm { oif, gradient, hybrid };

struct MembraneParams {
  double k_s = 0.0;     // neo-Hookean stretching, nN/um
  double k_slin = 0.0;  // linear stretching, nN/um
  double k_b = 0.0;     // bending, nN um
  double k_al = 0.0;    // local area, nN/um
  double k_ag = 0.0;    // global area, nN/um
  double k_v = 0.0;     // volume, nN/um^2
  double k_visc = 0.0;  // membrane viscosity (beyond the paper), nN us/um
  LocalAreaForm local_area = LocalAreaForm::oif;
};

// Table A2 of the paper: the RBC of Sections 6.1-6.2 and the sphere of 5.2.2.
constexpr MembraneParams paper_rbc_params() { return {0.009, 0.0, 0.007, 0.09, 0.9, 0.9, 0.0}; }
constexpr MembraneParams paper_sphere_params() { return {2.0, 0.0, 2.0, 2.0, 2.0, 2.0, 0.0}; }

// Throws std::invalid_argument naming the coefficient when one is negative or not finite.
void validate(const MembraneParams& p);

}  // namespace cytosol
