#pragma once
// Hat repulsion of two DPs (Section 4, Table A3; ESPResSo's hat):
//   F(d) = F_max (1 - d / c) and U(d) = F_max (c - d)^2 / (2 c) for d < c, both 0 from c on.
// Finite at d = 0 and continuous at the cutoff.
// d in um, F in nN (positive pushes the two apart), U in nN um (1e-15 J).
#include <stdexcept>
#include <string_view>

namespace cytosol::particles {

struct HatParams {
  double F_max = 0.6;      // nN, Table A3
  double cutoff_um = 0.4;  // c_hat = 2 r_h
};

class Hat {
 public:
  static constexpr std::string_view name = "hat";
  // Table A3 with c_hat = 2 r_h.
  static Hat paper(double r_h_um) { return Hat({.cutoff_um = 2.0 * r_h_um}); }

  explicit Hat(const HatParams& p) : p_(p), slope_(p.F_max / p.cutoff_um) {
    if (!(p.F_max >= 0.0)) throw std::invalid_argument("hat: F_max must be >= 0");
    if (!(p.cutoff_um > 0.0)) throw std::invalid_argument("hat: cutoff_um must be > 0");
  }
  const HatParams& params() const { return p_; }
  double cutoff_um() const { return p_.cutoff_um; }

  double force_nN(double d_um) const {
    return d_um < p_.cutoff_um ? p_.F_max - slope_ * d_um : 0.0;
  }
  double energy_nN_um(double d_um) const {
    const double gap = p_.cutoff_um - d_um;
    return d_um < p_.cutoff_um ? 0.5 * slope_ * gap * gap : 0.0;
  }
  double stiffness_nN_per_um(double d_um) const { return d_um < p_.cutoff_um ? slope_ : 0.0; }

 private:
  HatParams p_;
  double slope_;
};

}  // namespace cytosol::particles
