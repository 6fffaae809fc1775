#pragma once
// Soft-sphere repulsion of two DPs (Section 4, Table A3; ESPResSo's soft_sphere with offset 0):
//   F(d) = a n / d^(n+1) and U(d) = a / d^n for d < c, both 0 from c on.
// The cutoff is strict and unshifted, as in the paper: F and U jump to 0 at c.
// d in um, F in nN (positive pushes the two apart), U in nN um (1e-15 J), a in nN um^(n+1).
#include <cmath>
#include <stdexcept>
#include <string_view>

namespace cytosol::particles {

struct SoftSphereParams {
  double a = 0.00032;      // Table A3
  double n = 1.5;          // Table A3
  double cutoff_um = 0.4;  // c_soft = 2 r_h
};

class SoftSphere {
 public:
  static constexpr std::string_view name = "soft_sphere";
  // Table A3 with c_soft = 2 r_h.
  static SoftSphere paper(double r_h_um) { return SoftSphere({.cutoff_um = 2.0 * r_h_um}); }

  explicit SoftSphere(const SoftSphereParams& p)
      : p_(p),
        an_(p.a * p.n),
        exponent_(-(p.n + 1.0)),
        whole_(static_cast<int>(std::floor(p.n + 1.0))),
        half_(p.n + 1.0 - whole_ == 0.5) {
    if (!(p.a >= 0.0)) throw std::invalid_argument("soft_sphere: a must be >= 0");
    if (!(p.n > 0.0)) throw std::invalid_argument("soft_sphere: n must be > 0");
    if (!(p.cutoff_um > 0.0)) throw std::invalid_argument("soft_sphere: cutoff_um must be > 0");
  }
  const SoftSphereParams& params() const { return p_; }
  double cutoff_um() const { return p_.cutoff_um; }

  double force_nN(double d_um) const {
    return d_um < p_.cutoff_um ? an_ * inverse_power(d_um) : 0.0;
  }
  double energy_nN_um(double d_um) const {
    return d_um < p_.cutoff_um ? p_.a * std::pow(d_um, -p_.n) : 0.0;
  }
  // -dF/dd, nN/um: sets the explicit time-step bound.
  double stiffness_nN_per_um(double d_um) const { return (p_.n + 1.0) * force_nN(d_um) / d_um; }

 private:
  // d^-(n+1) by multiplications (and one sqrt) for the whole and half-integer n of the
  // paper (n = 1.5): std::pow would cost as much as the rest of a pair.
  double inverse_power(double d_um) const {
    if (whole_ > 8 || (!half_ && whole_ != p_.n + 1.0)) return std::pow(d_um, exponent_);
    const double inv = 1.0 / d_um;
    double out = half_ ? std::sqrt(inv) : 1.0;
    for (int k = 0; k < whole_; ++k) out *= inv;
    return out;
  }

  SoftSphereParams p_;
  double an_;
  double exponent_;
  int whole_;  // floor(n + 1)
  bool half_;  // n + 1 - floor(n + 1) == 1/2
};

}  // namespace cytosol::particles
